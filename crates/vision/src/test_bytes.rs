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
