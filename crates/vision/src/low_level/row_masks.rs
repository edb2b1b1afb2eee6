//! Per-row bit masks of a whole colour map: where a segment (a maximal stretch of one colour on a
//! row) starts, and which pixels have the colour of the pixel above them. Bit `x % 64` of a row's
//! word `x / 64` stands for pixel `x`; bits past the row end are clear, and each row has one more
//! word than it needs, always zero, so that 64 bits can be read from any pixel of the row.

use crate::low_level::instruction_set::Kernels;
#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::row_masks_compare;

const HIGH_BITS: u64 = 0x8080_8080_8080_8080;
const LOW_SEVEN: u64 = 0x7f7f_7f7f_7f7f_7f7f;
/// Multiplying by this gathers bit `8i` of a word into bit `56 + i`.
const GATHER_BYTE_BITS: u64 = 0x0102_0408_1020_4080;

/// The masks of every row of a colour map, reused from frame to frame.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub(crate) struct RowMasks {
    /// Words per row, the zero word included.
    pub(crate) stride: usize,
    /// Pixels that start a segment (pixel 0 of every row does).
    pub(crate) starts: Vec<u64>,
    /// Non-background pixels with the same colour as the pixel above (none on the first row).
    pub(crate) same_as_above: Vec<u64>,
}

impl RowMasks {
    /// Computes the masks of a `width x height` colour map (`width > 0`) with `kernels`.
    pub(crate) fn compute(&mut self, kernels: Kernels, color_map: &[u8], width: usize, height: usize) {
        assert!(width > 0 && color_map.len() == width * height, "colour map size must match width x height");
        self.stride = width.div_ceil(64) + 1;
        for mask in [&mut self.starts, &mut self.same_as_above] {
            mask.clear();
            mask.resize(self.stride * height, 0);
        }
        match kernels {
            #[cfg(target_arch = "x86_64")]
            Kernels::Avx512(token) => row_masks_compare::mark_avx512(token, color_map, width, self),
            #[cfg(target_arch = "x86_64")]
            Kernels::Avx2(token) => row_masks_compare::mark_avx2(token, color_map, width, self),
            Kernels::Portable => {
                for y in 0..height {
                    self.mark_row_portably(color_map, width, y, 0);
                }
            }
        }
    }

    /// Sizes the masks for a `width x height` colour map (`width > 0`) and returns their start and
    /// same-as-above words, row by row with each row's zero word, for the caller to fill whole.
    pub(crate) fn words_to_fill(&mut self, width: usize, height: usize) -> (&mut [u64], &mut [u64]) {
        assert!(width > 0, "rows of no pixels");
        self.stride = width.div_ceil(64) + 1;
        for mask in [&mut self.starts, &mut self.same_as_above] {
            mask.resize(self.stride * height, 0);
        }
        (&mut self.starts, &mut self.same_as_above)
    }

    /// The start bits of row `y` (with its zero word).
    #[inline(always)]
    pub(crate) fn starts(&self, y: usize) -> &[u64] {
        &self.starts[y * self.stride..(y + 1) * self.stride]
    }

    /// The same-as-above bits of row `y` (with its zero word).
    #[inline(always)]
    pub(crate) fn same_as_above(&self, y: usize) -> &[u64] {
        &self.same_as_above[y * self.stride..(y + 1) * self.stride]
    }

    /// Marks row `y` from pixel `from` (a multiple of 64) to the row end, eight pixels at a time.
    pub(crate) fn mark_row_portably(&mut self, color_map: &[u8], width: usize, y: usize, from: usize) {
        let row = &color_map[y * width..(y + 1) * width];
        let above = y.checked_sub(1).map(|above| &color_map[above * width..y * width]);
        let words = y * self.stride..(y + 1) * self.stride;
        let (starts, same_as_above) = (&mut self.starts[words.clone()], &mut self.same_as_above[words]);
        let mut previous_byte = row[from.saturating_sub(1)] as u64;
        for x in (from..width).step_by(8) {
            let eight = load_eight(row, x);
            let shift = x % 64;
            starts[x / 64] |= nonzero_bytes(eight ^ ((eight << 8) | previous_byte)) << shift;
            previous_byte = eight >> 56;
            if let Some(above) = above {
                let differs_from_above = nonzero_bytes(eight ^ load_eight(above, x));
                same_as_above[x / 64] |= (!differs_from_above & nonzero_bytes(eight)) << shift;
            }
        }
        starts[0] |= 1;
        clear_past_row_end(starts, width);
        clear_past_row_end(same_as_above, width);
    }
}

/// Clears the bits of a row's words past pixel `width - 1`.
pub(crate) fn clear_past_row_end(words: &mut [u64], width: usize) {
    if !width.is_multiple_of(64) {
        words[width / 64] &= (1u64 << (width % 64)) - 1;
    }
}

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

/// The bits of `words` for the pixels `start..start + 64` (zero past the row end), pixel `start` at
/// bit 0. `start` must be a pixel of the row.
#[inline(always)]
pub(crate) fn bits_from(words: &[u64], start: usize) -> u64 {
    assert!(start / 64 + 1 < words.len(), "pixel {start} is not in the row");
    // SAFETY: checked just above.
    unsafe { bits_from_unchecked(words, start) }
}

/// As [`bits_from`], without checking that the two words read exist.
///
/// # Safety
/// `start / 64 + 1 < words.len()`.
#[inline(always)]
pub(crate) unsafe fn bits_from_unchecked(words: &[u64], start: usize) -> u64 {
    let word = start / 64;
    // SAFETY: the caller guarantees both words exist.
    let (low, high) = unsafe { (*words.get_unchecked(word), *words.get_unchecked(word + 1)) };
    ((((high as u128) << 64) | low as u128) >> (start % 64)) as u64
}

/// The low `count` bits of `bits` (all of them when `count >= 64`).
#[inline(always)]
pub(crate) fn low_bits(bits: u64, count: usize) -> u64 {
    if count >= 64 { bits } else { bits & ((1u64 << count) - 1) }
}

/// Entries of room that [`list_set_bits`] and its vector form need past the last pixel listed.
pub(crate) const LISTING_SLACK: usize = 32;

/// Writes the pixel of each set bit of `words` (bit `x % 64` of word `x / 64`, pixels below 65536),
/// in increasing order, to the front of `pixels`, and returns how many there are. `pixels` needs
/// room for every bit of `words` that could be set, `64 * words.len()`, or for the set bits and
/// [`LISTING_SLACK`] more.
#[inline(always)]
pub(crate) fn list_set_bits(words: &[u64], pixels: &mut [u16]) -> usize {
    let mut count = 0;
    for (word_index, &word) in words.iter().enumerate() {
        let first_pixel = (word_index * 64) as u16;
        let set_bits = word.count_ones() as usize;
        let mut bits = word;
        // Eight places a step, whether or not they are set bits (the entries past the count are
        // scratch): the loop's branch is taken once every eight bits rather than once a bit.
        let mut at = count;
        while at < count + set_bits {
            for place in &mut pixels[at..at + 8] {
                *place = first_pixel + bits.trailing_zeros() as u16;
                bits &= bits.wrapping_sub(1);
            }
            at += 8;
        }
        count += set_bits;
    }
    count
}

/// Calls `on_start(x)` for each pixel `x` in `start..end` whose bit is set while the bit of `x - 1`
/// is clear or `x == start`: the first pixel of every stretch of set bits within the range.
pub(crate) fn for_each_stretch_start(words: &[u64], start: usize, end: usize, mut on_start: impl FnMut(usize)) {
    let mut carry = 0u64;
    let mut x = start;
    while x < end {
        let length = (end - x).min(64);
        let bits = low_bits(bits_from(words, x), length);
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
    use crate::low_level::instruction_set::each_available_kernels;

    fn set_bits(words: &[u64], length: usize) -> Vec<usize> {
        (0..length).filter(|&x| words[x / 64] >> (x % 64) & 1 == 1).collect()
    }

    /// Row 1 of a three-row map and its neighbours, 150 pixels wide.
    fn three_rows() -> Vec<u8> {
        let mut above = vec![0u8; 150];
        above[5..7].fill(2);
        above[63..66].fill(1);
        above[140..150].fill(4);
        let mut row = vec![0u8; 150];
        row[3..9].fill(2); // crosses an eight-pixel chunk
        row[60..70].fill(1); // crosses a 64-bit word
        row[147] = 4; // in the tail
        let below = vec![9u8; 150];
        [above, row, below].concat()
    }

    #[test]
    fn starts_and_same_as_above_over_chunks_words_and_tails() {
        let color_map = three_rows();
        let mut masks = RowMasks::default();
        masks.compute(Kernels::Portable, &color_map, 150, 3);
        assert_eq!(set_bits(masks.starts(1), 150), [0, 3, 9, 60, 70, 147, 148]);
        assert_eq!(set_bits(masks.same_as_above(0), 150), Vec::<usize>::new());
        assert_eq!(set_bits(masks.same_as_above(1), 150), [5, 6, 63, 64, 65, 147], "background never matches");
        assert_eq!(set_bits(masks.starts(2), 150), [0]);
        assert_eq!(masks.starts(2).len(), 4, "three words and the zero word");
        masks.compute(Kernels::Portable, &[7; 10], 5, 2);
        assert_eq!((set_bits(masks.starts(1), 5), set_bits(masks.same_as_above(1), 5)), (vec![0], vec![0, 1, 2, 3, 4]));
    }

    #[test]
    fn every_vector_kernel_marks_as_the_portable_code_does() {
        for (width, height) in [(150, 3), (64, 4), (1, 5), (200, 2), (63, 3), (97, 6)] {
            let color_map: Vec<u8> = (0..width * height).map(|i| ((i * 7919) % 13 % 3) as u8).collect();
            let mut portable = RowMasks::default();
            portable.compute(Kernels::Portable, &color_map, width, height);
            portable.starts.fill(0);
            portable.same_as_above.fill(0);
            for y in 0..height {
                portable.mark_row_portably(&color_map, width, y, 0);
            }
            for kernels in each_available_kernels("row masks") {
                let mut vector = portable.clone();
                vector.starts.fill(0);
                vector.same_as_above.fill(0);
                vector.compute(kernels, &color_map, width, height);
                assert_eq!(
                    (&vector.starts, &vector.same_as_above),
                    (&portable.starts, &portable.same_as_above),
                    "{:?} at {width}x{height}",
                    kernels.instruction_set()
                );
            }
        }
    }

    #[test]
    fn set_bits_are_listed_in_order_by_both_forms() {
        let words = [0x8000_0000_0001_0003u64, 0, u64::MAX, 0x8000_0001_8000_0001];
        let expected: Vec<u16> = [0, 1, 16, 63].into_iter().chain(128..192).chain([192, 223, 224, 255]).collect();
        let mut pixels = vec![0u16; 64 * words.len()];
        let count = list_set_bits(&words, &mut pixels);
        assert_eq!(&pixels[..count], &expected[..]);
        #[cfg(target_arch = "x86_64")]
        match crate::low_level::x86::tokens::Avx512Token::detect() {
            Some(token) => {
                let mut pixels = vec![0u16; expected.len() + LISTING_SLACK];
                let count = crate::low_level::x86::row_masks_compress::list_set_bits(token, &words, &mut pixels);
                assert_eq!(&pixels[..count], &expected[..]);
            }
            None => eprintln!("set bits listed: skipped the avx512 compress (this processor has no AVX-512)"),
        }
    }

    #[test]
    fn bits_and_stretches_in_ranges() {
        let words = [0b1011_0110u64 | (1 << 63), 0b11, 0];
        assert_eq!(low_bits(bits_from(&words, 1), 4), 0b1011);
        assert_eq!(bits_from(&words, 63), 0b111);
        assert_eq!(low_bits(bits_from(&words, 0), 64), words[0]);
        let mut starts = Vec::new();
        for_each_stretch_start(&words, 0, 128, |x| starts.push(x));
        assert_eq!(starts, [1, 4, 7, 63], "the stretch 63..66 crosses the word boundary once");
        starts.clear();
        for_each_stretch_start(&words, 2, 5, |x| starts.push(x));
        assert_eq!(starts, [2, 4]);
    }
}
