//! Per-row bit masks of the colour map, eight pixels at a time (one `u64` per eight bytes): where
//! a segment (a maximal stretch of one colour) starts, and which pixels have the colour of the pixel
//! above them. Bit `x % 64` of word `x / 64` stands for pixel `x`; bits past the row end are clear.

const HIGH_BITS: u64 = 0x8080_8080_8080_8080;
const LOW_SEVEN: u64 = 0x7f7f_7f7f_7f7f_7f7f;
/// Multiplying by this gathers bit `8i` of a word into bit `56 + i`.
const GATHER_BYTE_BITS: u64 = 0x0102_0408_1020_4080;

/// One bit per byte of `word` (bit `i` for byte `i`), set where the byte is non-zero.
#[inline(always)]
fn nonzero_bytes(word: u64) -> u64 {
    let high = (((word & LOW_SEVEN).wrapping_add(LOW_SEVEN)) | word) & HIGH_BITS;
    ((high >> 7).wrapping_mul(GATHER_BYTE_BITS)) >> 56
}

/// Eight bytes of `bytes` from `start`, little-endian, zero past the end.
#[inline(always)]
fn load_eight(bytes: &[u8], start: usize) -> u64 {
    match bytes.get(start..start + 8) {
        Some(chunk) => u64::from_le_bytes(chunk.try_into().expect("eight bytes")),
        None => {
            let available = &bytes[start.min(bytes.len())..];
            let mut padded = [0u8; 8];
            padded[..available.len().min(8)].copy_from_slice(&available[..available.len().min(8)]);
            u64::from_le_bytes(padded)
        }
    }
}

/// The masks of one row, reused from row to row.
#[derive(Debug, Clone, Default)]
pub struct RowMasks {
    /// Pixels that start a segment (pixel 0 always does).
    pub starts: Vec<u64>,
    /// Non-background pixels with the same colour as the pixel above (none on the first row).
    pub same_as_above: Vec<u64>,
}

impl RowMasks {
    /// Computes the masks of `row`, given the row above it if there is one.
    pub fn compute(&mut self, row: &[u8], row_above: Option<&[u8]>) {
        let words = row.len().div_ceil(64);
        for mask in [&mut self.starts, &mut self.same_as_above] {
            mask.clear();
            mask.resize(words, 0);
        }
        let (starts, same_as_above) = (&mut self.starts[..], &mut self.same_as_above[..]);
        #[cfg(target_arch = "x86_64")]
        let sixteen_wise = sixteen_at_a_time::mark(row, row_above, starts, same_as_above);
        #[cfg(not(target_arch = "x86_64"))]
        let sixteen_wise = 0..0;
        if sixteen_wise.is_empty() {
            mark_eight_at_a_time(row, row_above, 0..row.len(), starts, same_as_above);
        } else {
            mark_eight_at_a_time(row, row_above, 0..sixteen_wise.start, starts, same_as_above);
            mark_eight_at_a_time(row, row_above, sixteen_wise.end..row.len(), starts, same_as_above);
        }
        starts[0] |= 1;
        if !row.len().is_multiple_of(64) {
            let keep = (1u64 << (row.len() % 64)) - 1;
            starts[words - 1] &= keep;
            same_as_above[words - 1] &= keep;
        }
    }
}

/// Marks the pixels of `pixels` (a range starting at a multiple of 8) eight at a time, portably.
fn mark_eight_at_a_time(
    row: &[u8],
    row_above: Option<&[u8]>,
    pixels: std::ops::Range<usize>,
    starts: &mut [u64],
    same_as_above: &mut [u64],
) {
    let mut previous_byte = row[pixels.start.saturating_sub(1)] as u64;
    for x in pixels.step_by(8) {
        let eight = load_eight(row, x);
        let shift = x % 64;
        starts[x / 64] |= nonzero_bytes(eight ^ ((eight << 8) | previous_byte)) << shift;
        previous_byte = eight >> 56;
        if let Some(above) = row_above {
            let differs_from_above = nonzero_bytes(eight ^ load_eight(above, x));
            same_as_above[x / 64] |= (!differs_from_above & nonzero_bytes(eight)) << shift;
        }
    }
}

/// The masks sixteen pixels at a time with SSE2, which every x86-64 processor has.
#[cfg(target_arch = "x86_64")]
mod sixteen_at_a_time {
    use std::arch::x86_64::{__m128i, _mm_cmpeq_epi8, _mm_loadu_si128, _mm_movemask_epi8, _mm_setzero_si128};
    use std::ops::Range;

    /// Sixteen bytes of `bytes` from `start`; `start + 16 <= bytes.len()`.
    #[inline(always)]
    fn load_sixteen(bytes: &[u8], start: usize) -> __m128i {
        let chunk = &bytes[start..start + 16];
        // SAFETY: `chunk` holds sixteen readable bytes; the load has no alignment requirement.
        unsafe { _mm_loadu_si128(chunk.as_ptr().cast()) }
    }

    /// One bit per byte, set where the bytes of `a` and `b` are equal.
    #[inline(always)]
    fn equal_bytes(a: __m128i, b: __m128i) -> u64 {
        // SAFETY: SSE2 is part of every x86-64 processor; the intrinsics touch no memory.
        unsafe { _mm_movemask_epi8(_mm_cmpeq_epi8(a, b)) as u16 as u64 }
    }

    /// Marks the whole blocks of sixteen pixels after the first (whose first pixel has no left
    /// neighbour to load) and returns the pixels it marked (empty for rows under 32 pixels).
    pub fn mark(row: &[u8], row_above: Option<&[u8]>, starts: &mut [u64], same_as_above: &mut [u64]) -> Range<usize> {
        let blocks = row.len() / 16;
        if blocks < 2 {
            return 0..0;
        }
        // SAFETY: SSE2 is part of every x86-64 processor.
        let zero = unsafe { _mm_setzero_si128() };
        for x in (16..blocks * 16).step_by(16) {
            let pixels = load_sixteen(row, x);
            let shift = x % 64;
            starts[x / 64] |= (!equal_bytes(pixels, load_sixteen(row, x - 1)) & 0xffff) << shift;
            if let Some(above) = row_above {
                let colored = !equal_bytes(pixels, zero) & 0xffff;
                same_as_above[x / 64] |= (equal_bytes(pixels, load_sixteen(above, x)) & colored) << shift;
            }
        }
        16..blocks * 16
    }
}

/// The bits of `words` for pixels `start..start + length`, shifted down so that pixel `start` is
/// bit 0, when they lie in one word; `None` when they cross a word boundary.
#[inline(always)]
pub fn bits_in_one_word(words: &[u64], start: usize, length: usize) -> Option<u64> {
    let offset = start % 64;
    if offset + length > 64 {
        return None;
    }
    let low_mask = if length == 64 { u64::MAX } else { (1u64 << length) - 1 };
    Some((words[start / 64] >> offset) & low_mask)
}

/// Calls `on_start(x)` for each pixel `x` in `start..end` whose bit is set while the bit of `x - 1`
/// is clear or `x == start`: the first pixel of every stretch of set bits within the range.
pub fn for_each_stretch_start(words: &[u64], start: usize, end: usize, mut on_start: impl FnMut(usize)) {
    let mut carry = 0u64;
    let mut x = start;
    while x < end {
        let offset = x % 64;
        let length = (64 - offset).min(end - x);
        let low_mask = if length == 64 { u64::MAX } else { (1u64 << length) - 1 };
        let bits = (words[x / 64] >> offset) & low_mask;
        let mut stretch_starts = bits & !((bits << 1) | carry);
        while stretch_starts != 0 {
            on_start(x + stretch_starts.trailing_zeros() as usize);
            stretch_starts &= stretch_starts - 1;
        }
        carry = (bits >> (length - 1)) & 1;
        x += length;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set_bits(words: &[u64], length: usize) -> Vec<usize> {
        (0..length).filter(|&x| words[x / 64] >> (x % 64) & 1 == 1).collect()
    }

    #[test]
    fn starts_and_same_as_above_over_chunks_words_and_tails() {
        let mut row = vec![0u8; 150];
        row[3..9].fill(2); // crosses an eight-pixel chunk
        row[60..70].fill(1); // crosses a 64-bit word
        row[147] = 4; // in the tail
        let mut above = vec![0u8; 150];
        above[5..7].fill(2);
        above[63..66].fill(1);
        above[140..150].fill(4);
        let mut masks = RowMasks::default();
        masks.compute(&row, None);
        assert_eq!(set_bits(&masks.starts, 150), [0, 3, 9, 60, 70, 147, 148]);
        assert_eq!(set_bits(&masks.same_as_above, 150), Vec::<usize>::new());
        masks.compute(&row, Some(&above));
        assert_eq!(set_bits(&masks.same_as_above, 150), [5, 6, 63, 64, 65, 147], "background never matches");
        masks.compute(&[7; 5], Some(&[7; 5]));
        assert_eq!((set_bits(&masks.starts, 5), set_bits(&masks.same_as_above, 5)), (vec![0], vec![0, 1, 2, 3, 4]));
    }

    #[test]
    fn bits_and_stretches_in_ranges() {
        let words = [0b1011_0110u64 | (1 << 63), 0b11];
        assert_eq!(bits_in_one_word(&words, 1, 4), Some(0b1011));
        assert_eq!(bits_in_one_word(&words, 60, 8), None);
        assert_eq!(bits_in_one_word(&words, 0, 64), Some(words[0]));
        let mut starts = Vec::new();
        for_each_stretch_start(&words, 0, 128, |x| starts.push(x));
        assert_eq!(starts, [1, 4, 7, 63], "the stretch 63..66 crosses the word boundary once");
        starts.clear();
        for_each_stretch_start(&words, 2, 5, |x| starts.push(x));
        assert_eq!(starts, [2, 4]);
    }
}
