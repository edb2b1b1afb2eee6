//! A colour map's segment starts and same-as-above pixels as bit masks over the whole frame, in
//! pixel order (bit `p % 64` of word `p / 64` for pixel `p`), as the vector classification marks
//! them while it writes the map, sixty-four pixels a step; [`RowMasks`](crate::low_level::row_masks::RowMasks)
//! turns them into its per-row words, so that the map is not read again to mark it.

use crate::low_level::instruction_set::Kernels;
use crate::low_level::row_masks::{RowMasks, bits_from, clear_past_row_end};
#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::flat_marks_avx512;

/// Zero words past the last word of pixels: the vector making of the rows loads 16 words from one
/// word past any row's first.
pub(crate) const FLAT_SLACK: usize = 17;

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
    pub(crate) fn fill_rows(&self, kernels: Kernels, width: usize, height: usize, masks: &mut RowMasks) {
        assert!(width > 0 && self.starts.len() >= (width * height).div_ceil(64) + FLAT_SLACK, "marks of another map");
        assert!(self.same_as_above.len() == self.starts.len());
        match kernels {
            #[cfg(target_arch = "x86_64")]
            Kernels::Avx512(token) => flat_marks_avx512::fill_rows(token, self, width, height, masks),
            _ => self.fill_rows_portably(width, height, masks),
        }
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
}

/// Whether `pixel` is coloured and has the colour of the pixel above it.
fn same_as_above(color_map: &[u8], width: usize, pixel: usize) -> bool {
    pixel >= width && color_map[pixel] != 0 && color_map[pixel] == color_map[pixel - width]
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::low_level::instruction_set::each_available_kernels;

    /// Marks made pixel by pixel, as a kernel that did nothing would leave them.
    pub(crate) fn marked_portably(color_map: &[u8], width: usize) -> FlatMarks {
        let mut marks = FlatMarks::default();
        marks.resize(color_map.len());
        marks.mark_rest(color_map, width, 0);
        marks
    }

    #[test]
    fn rows_made_from_the_flat_marks_are_the_masks_of_the_map() {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x6a09_e667_f3bc_c908);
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
            expected.compute(Kernels::Portable, &color_map, width, height);
            for kernels in each_available_kernels("flat marks to rows") {
                marks.fill_rows(kernels, width, height, &mut vector_rows);
                assert_eq!(vector_rows, expected, "{width} x {height}, {:?}", kernels.instruction_set());
            }
            marks.fill_rows_portably(width, height, &mut portable_rows);
            assert_eq!(portable_rows, expected, "{width} x {height}, portably");
        }
    }
}
