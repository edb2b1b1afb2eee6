//! A colour map's segment starts and same-as-above pixels as bit masks over the whole frame, in
//! pixel order (bit `p % 64` of word `p / 64` for pixel `p`), as the vector classification marks
//! them while it writes the map, sixty-four pixels a step; [`RowMasks`](crate::row_masks::RowMasks)
//! turns them into its per-row words, so that the map is not read again to mark it.

use crate::row_masks::{RowMasks, bits_from, clear_past_row_end};

/// Zero words past the last word of pixels: the vector making of the rows loads 16 words from one
/// word past any row's first.
const FLAT_SLACK: usize = 17;

/// The flat marks of one colour map, reused from frame to frame.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub(crate) struct FlatMarks {
    /// Pixels whose colour differs from the pixel before them in frame order (the first pixel of
    /// each row starts a segment whatever this says: the rows mark it).
    pub(crate) starts: Vec<u64>,
    /// Coloured pixels with the colour of the pixel a row above (none on the first row).
    pub(crate) same_as_above: Vec<u64>,
}

impl FlatMarks {
    /// Sizes the masks for `pixels` pixels: a word per 64 and [`FLAT_SLACK`] zero words more, which
    /// the making of the rows reads past the last pixel. The words of pixels are left to be marked.
    pub(crate) fn resize(&mut self, pixels: usize) {
        let words = pixels.div_ceil(64);
        for mask in [&mut self.starts, &mut self.same_as_above] {
            mask.resize(words + FLAT_SLACK, 0);
            // As a fixed-size array: a fill of a slice calls `memset`.
            *<&mut [u64; FLAT_SLACK]>::try_from(&mut mask[words..]).expect("the slack words") = [0; FLAT_SLACK];
        }
    }

    /// Marks, pixel by pixel, what a kernel that did the first `done` pixels (whole words) of
    /// `color_map` left: the same-as-above words of its steps that begin on the first row, and
    /// both masks of the pixels after `done`.
    pub(crate) fn mark_rest(&mut self, color_map: &[u8], width: usize, done: usize) {
        assert!(done.is_multiple_of(64) && done <= color_map.len() && width > 0);
        assert!(self.starts.len() > color_map.len() / 64 && self.same_as_above.len() == self.starts.len());
        let first_row_steps = width.div_ceil(64).min(done / 64);
        self.same_as_above[..first_row_steps].fill(0);
        for pixel in width.min(done)..first_row_steps * 64 {
            self.same_as_above[pixel / 64] |= u64::from(same_as_above(color_map, width, pixel)) << (pixel % 64);
        }
        let tail_words = done / 64..color_map.len().div_ceil(64);
        self.starts[tail_words.clone()].fill(0);
        self.same_as_above[tail_words].fill(0);
        for pixel in done..color_map.len() {
            let starts = pixel == 0 || color_map[pixel] != color_map[pixel - 1];
            self.starts[pixel / 64] |= u64::from(starts) << (pixel % 64);
            self.same_as_above[pixel / 64] |= u64::from(same_as_above(color_map, width, pixel)) << (pixel % 64);
        }
    }

    /// Fills `masks` for a `width x height` colour map from these marks (made for it): each row's
    /// words are the flat words shifted to the row's first pixel, the first pixel marked as a start
    /// and the bits past the row end cleared.
    pub(crate) fn fill_rows(&self, width: usize, height: usize, masks: &mut RowMasks) {
        assert!(width > 0 && self.starts.len() >= (width * height).div_ceil(64) + FLAT_SLACK, "marks of another map");
        assert!(self.same_as_above.len() == self.starts.len());
        #[cfg(target_arch = "x86_64")]
        if is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("avx512vbmi2") {
            // SAFETY: the features are present, and the marks have the slack the loads need
            // (checked above).
            unsafe { self.fill_rows_avx512(width, height, masks) };
            return;
        }
        self.fill_rows_portably(width, height, masks);
    }

    /// [`fill_rows`](Self::fill_rows) a word at a time.
    fn fill_rows_portably(&self, width: usize, height: usize, masks: &mut RowMasks) {
        let stride = width.div_ceil(64) + 1;
        let (starts, same_as_above) = masks.words_to_fill(width, height);
        for ((y, row_starts), row_same) in
            starts.chunks_exact_mut(stride).enumerate().zip(same_as_above.chunks_exact_mut(stride))
        {
            let (row_starts, zero_start) = row_starts.split_at_mut(stride - 1);
            let (row_same, zero_same) = row_same.split_at_mut(stride - 1);
            for (word, (start_bits, same_bits)) in row_starts.iter_mut().zip(row_same.iter_mut()).enumerate() {
                *start_bits = bits_from(&self.starts, y * width + 64 * word);
                *same_bits = bits_from(&self.same_as_above, y * width + 64 * word);
            }
            row_starts[0] |= 1;
            (zero_start[0], zero_same[0]) = (0, 0);
            clear_past_row_end(row_starts, width);
            clear_past_row_end(row_same, width);
        }
    }

    /// [`fill_rows`](Self::fill_rows) eight words at a time: each row's eight words from two loads
    /// one word apart and a funnel shift by the row's first bit (VBMI2), masked to the row and
    /// stored under a mask.
    ///
    /// # Safety
    /// AVX-512 F and VBMI2 must be present, and the marks sized for the map.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512vbmi2")]
    unsafe fn fill_rows_avx512(&self, width: usize, height: usize, masks: &mut RowMasks) {
        use std::arch::x86_64::*;
        let stride = width.div_ceil(64) + 1;
        let (starts, same_as_above) = masks.words_to_fill(width, height);
        let lanes = _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7);
        for chunk in 0..stride.div_ceil(8) {
            let first_word = 8 * chunk;
            // The bits of each lane's word within the row: all of a whole word, the low
            // `width % 64` of the last if partial, none from the zero word on.
            let words = _mm512_add_epi64(lanes, _mm512_set1_epi64(first_word as i64));
            let whole = _mm512_cmplt_epu64_mask(words, _mm512_set1_epi64((width / 64) as i64));
            let partial = _mm512_cmpeq_epi64_mask(words, _mm512_set1_epi64((width / 64) as i64));
            let last_bits = (1u64 << (width % 64)) - 1;
            let in_row =
                _mm512_mask_mov_epi64(_mm512_maskz_set1_epi64(whole, -1), partial, _mm512_set1_epi64(last_bits as i64));
            let row_start = _mm512_maskz_set1_epi64(u8::from(chunk == 0), 1);
            let stored = ((1u32 << (stride - first_word).min(8)) - 1) as u8;
            for y in 0..height {
                let first_pixel = y * width + 64 * first_word;
                let shift = _mm512_set1_epi64((first_pixel % 64) as i64);
                let at = first_pixel / 64;
                // SAFETY: the loads reach word `at + 8` of marks with `FLAT_SLACK` words past the
                // map's (this function's contract); the stores write the row's words of this chunk.
                unsafe {
                    let row_words = |flat: &[u64]| {
                        let low = _mm512_loadu_si512(flat.as_ptr().add(at).cast());
                        let high = _mm512_loadu_si512(flat.as_ptr().add(at + 1).cast());
                        _mm512_and_si512(_mm512_shrdv_epi64(low, high, shift), in_row)
                    };
                    let out = y * stride + first_word;
                    let start_words = _mm512_or_si512(row_words(&self.starts), row_start);
                    _mm512_mask_storeu_epi64(starts.as_mut_ptr().add(out).cast(), stored, start_words);
                    let same_words = row_words(&self.same_as_above);
                    _mm512_mask_storeu_epi64(same_as_above.as_mut_ptr().add(out).cast(), stored, same_words);
                }
            }
        }
    }
}

/// Marks a colour map's 64-pixel steps into flat marks, in order, as they are classified
/// (AVX-512 BW and VBMI): where each pixel differs from the pixel before it, and, for steps that
/// begin past the first row, where each is coloured and equals the pixel `width` before it, which
/// an earlier step wrote. The steps on the first row get no same-as-above word.
#[cfg(target_arch = "x86_64")]
pub(crate) struct StepMarker {
    /// Byte `i` of the pixels before a step: byte 63 of the step before, then bytes 0 to 62.
    one_back: std::arch::x86_64::__m512i,
    /// The classes of the step marked last (none yet: zero).
    before: std::arch::x86_64::__m512i,
}

#[cfg(target_arch = "x86_64")]
impl StepMarker {
    /// A marker for a map's first step.
    #[target_feature(enable = "avx512f,avx512bw")]
    pub(crate) fn new() -> Self {
        use std::arch::x86_64::*;
        // Byte i of the two-register permute: 63 + i (the step before's last byte, then this one's).
        let one_back = _mm512_add_epi8(_mm512_set1_epi8(63), crate::row_masks::bit_places());
        Self { one_back, before: _mm512_setzero_si512() }
    }

    /// Marks the step of `classes`, the pixels from `start`, the step after the one marked last
    /// (the first, from 0, gets its first pixel marked as a start).
    ///
    /// # Safety
    /// AVX-512 F, BW and VBMI must be present; the marks need a word for the step, and where
    /// `start >= width`, `color_map` must hold the 64 pixels from `start - width`.
    #[inline(always)]
    pub(crate) unsafe fn mark(
        &mut self,
        classes: std::arch::x86_64::__m512i,
        start: usize,
        width: usize,
        color_map: &[u8],
        marks: &mut FlatMarks,
    ) {
        use std::arch::x86_64::*;
        // SAFETY: the caller guarantees the features, the marks' word and the pixels above.
        unsafe {
            let previous = _mm512_permutex2var_epi8(self.before, self.one_back, classes);
            let starts = _mm512_cmpneq_epi8_mask(classes, previous) | u64::from(start == 0);
            *marks.starts.get_unchecked_mut(start / 64) = starts;
            if start >= width {
                let above = _mm512_loadu_si512(color_map.as_ptr().add(start - width).cast());
                let colored = _mm512_test_epi8_mask(classes, classes);
                *marks.same_as_above.get_unchecked_mut(start / 64) =
                    _mm512_mask_cmpeq_epi8_mask(colored, classes, above);
            }
        }
        self.before = classes;
    }
}

/// Whether `pixel` is coloured and has the colour of the pixel above it.
fn same_as_above(color_map: &[u8], width: usize, pixel: usize) -> bool {
    pixel >= width && color_map[pixel] != 0 && color_map[pixel] == color_map[pixel - width]
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Marks made pixel by pixel, as a kernel that did nothing would leave them.
    pub(crate) fn marked_portably(color_map: &[u8], width: usize) -> FlatMarks {
        let mut marks = FlatMarks::default();
        marks.resize(color_map.len());
        marks.mark_rest(color_map, width, 0);
        marks
    }

    #[test]
    fn rows_made_from_the_flat_marks_are_the_masks_of_the_map() {
        let mut next_byte = crate::test_bytes::byte_source(0x6a09_e667_f3bc_c908);
        // Rows of one word and less, rows ending mid-word and on a word, rows of more than one
        // register of words; maps of whole and partial words; buffers reused wide to narrow.
        let sizes = [(176, 144), (64, 3), (65, 4), (100, 1), (1000, 3), (1100, 2), (640, 5), (7, 9), (1, 3)];
        let (mut vector_rows, mut portable_rows) = (RowMasks::default(), RowMasks::default());
        for (width, height) in sizes {
            // Stretches of one to four pixels of three colours, background among them.
            let mut color_map = Vec::with_capacity(width * height);
            while color_map.len() < width * height {
                let (color, length) = (next_byte() % 3, 1 + next_byte() as usize % 4);
                color_map.extend(std::iter::repeat_n(color, length));
            }
            color_map.truncate(width * height);
            let marks = marked_portably(&color_map, width);
            let mut expected = RowMasks::default();
            expected.compute(&color_map, width, height);
            marks.fill_rows(width, height, &mut vector_rows);
            assert_eq!(vector_rows, expected, "{width} x {height}");
            marks.fill_rows_portably(width, height, &mut portable_rows);
            assert_eq!(portable_rows, expected, "{width} x {height}, portably");
        }
    }
}
