//! Repeatable pseudo-random bytes for unit tests (xorshift64).

/// A generator of bytes from `seed` (non-zero); the same seed gives the same bytes.
pub(crate) fn byte_source(seed: u64) -> impl FnMut() -> u8 {
    let mut state = seed;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 24) as u8
    }
}

/// A threshold table of `bits` whose cells hold classes below `classes`, drawn from `next_byte`
/// cell by cell.
pub(crate) fn random_table(
    bits: crate::TableBits,
    classes: u8,
    next_byte: &mut impl FnMut() -> u8,
) -> crate::ThresholdTable {
    let mut table = crate::ThresholdTable::new(bits);
    for cell in table.cells_mut() {
        *cell = next_byte() % classes;
    }
    table
}
