//! The AVX-512 kernels of the flat marks: marking each 64-pixel step as the classification writes
//! it, and making the rows' mask words from the marks eight words at a time.

use std::arch::x86_64::*;

use crate::low_level::flat_marks::{FLAT_SLACK, FlatMarks};
use crate::low_level::row_masks::RowMasks;
use crate::low_level::x86::tokens::Avx512Token;

/// [`FlatMarks::fill_rows`] with AVX-512.
pub(crate) fn fill_rows(token: Avx512Token, marks: &FlatMarks, width: usize, height: usize, masks: &mut RowMasks) {
    let _ = token;
    assert!(width > 0 && marks.starts.len() >= (width * height).div_ceil(64) + FLAT_SLACK, "marks of another map");
    assert!(marks.same_as_above.len() == marks.starts.len());
    // SAFETY: the token proves the features, and the marks have the slack the loads need (checked
    // above).
    unsafe { fill_rows_kernel(marks, width, height, masks) }
}

/// [`FlatMarks::fill_rows`] eight words at a time: each row's eight words from two loads
/// one word apart and a funnel shift by the row's first bit (VBMI2), masked to the row and
/// stored under a mask.
///
/// # Safety
/// AVX-512 F and VBMI2 must be present, and the marks sized for the map.
#[target_feature(enable = "avx512f,avx512vbmi2")]
unsafe fn fill_rows_kernel(marks: &FlatMarks, width: usize, height: usize, masks: &mut RowMasks) {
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
                let start_words = _mm512_or_si512(row_words(&marks.starts), row_start);
                _mm512_mask_storeu_epi64(starts.as_mut_ptr().add(out).cast(), stored, start_words);
                let same_words = row_words(&marks.same_as_above);
                _mm512_mask_storeu_epi64(same_as_above.as_mut_ptr().add(out).cast(), stored, same_words);
            }
        }
    }
}

/// Marks a colour map's 64-pixel steps into flat marks, in order, as they are classified
/// (AVX-512 BW and VBMI): where each pixel differs from the pixel before it, and, for steps that
/// begin past the first row, where each is coloured and equals the pixel `width` before it, which
/// an earlier step wrote. The steps on the first row get no same-as-above word.
pub(crate) struct StepMarker {
    /// Byte `i` of the pixels before a step: byte 63 of the step before, then bytes 0 to 62.
    one_back: __m512i,
    /// The classes of the step marked last (none yet: zero).
    before: __m512i,
}

impl StepMarker {
    /// A marker for a map's first step.
    #[target_feature(enable = "avx512f,avx512bw")]
    pub(crate) fn new() -> Self {
        // Byte i of the two-register permute: 63 + i (the step before's last byte, then this one's).
        let one_back = _mm512_add_epi8(_mm512_set1_epi8(63), crate::low_level::x86::row_masks_compress::bit_places());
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
        classes: __m512i,
        start: usize,
        width: usize,
        color_map: &[u8],
        marks: &mut FlatMarks,
    ) {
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
