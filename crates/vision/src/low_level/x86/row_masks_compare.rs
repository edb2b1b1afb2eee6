//! The row masks a 64-pixel word at a time with vector byte compares: one AVX-512 BW compare per
//! word, or two AVX2 compares.

use std::arch::x86_64::{
    __m256i, _mm256_cmpeq_epi8, _mm256_loadu_si256, _mm256_movemask_epi8, _mm256_setzero_si256, _mm512_cmpeq_epi8_mask,
    _mm512_cmpneq_epi8_mask, _mm512_loadu_si512, _mm512_setzero_si512,
};

use crate::low_level::row_masks::{RowMasks, clear_past_row_end};
use crate::low_level::x86::tokens::{Avx2Token, Avx512Token};

/// Marks every row of the map, which must be `width` wide, a compare a word.
pub(crate) fn mark_avx512(token: Avx512Token, color_map: &[u8], width: usize, masks: &mut RowMasks) {
    let _ = token;
    // SAFETY: the token proves the features.
    unsafe { mark_avx512_kernel(color_map, width, masks) }
}

/// Marks every row of the map, which must be `width` wide, two compares a word.
pub(crate) fn mark_avx2(token: Avx2Token, color_map: &[u8], width: usize, masks: &mut RowMasks) {
    let _ = token;
    // SAFETY: the token proves the features.
    unsafe { mark_avx2_kernel(color_map, width, masks) }
}

/// [`mark_avx512`]'s body.
#[target_feature(enable = "avx512f,avx512bw")]
unsafe fn mark_avx512_kernel(color_map: &[u8], width: usize, masks: &mut RowMasks) {
    mark_rows(color_map, width, masks, |at| {
        // SAFETY: `mark_rows` passes words whose loads are in bounds; they need no alignment.
        unsafe {
            let pixels = _mm512_loadu_si512(color_map.as_ptr().add(at).cast());
            let previous = _mm512_loadu_si512(color_map.as_ptr().add(at - 1).cast());
            let above = _mm512_loadu_si512(color_map.as_ptr().add(at - width).cast());
            let colored = _mm512_cmpneq_epi8_mask(pixels, _mm512_setzero_si512());
            (_mm512_cmpneq_epi8_mask(pixels, previous), _mm512_cmpeq_epi8_mask(pixels, above) & colored)
        }
    });
}

/// [`mark_avx2`]'s body.
#[target_feature(enable = "avx2")]
unsafe fn mark_avx2_kernel(color_map: &[u8], width: usize, masks: &mut RowMasks) {
    mark_rows(color_map, width, masks, |at| {
        // Bits set where the 32 bytes from `a` and from `b` are equal.
        let equal = |a: usize, b: usize| -> u64 {
            // SAFETY: as below: `a` and `b` are within the word's loads.
            unsafe {
                let load = |from: usize| _mm256_loadu_si256(color_map.as_ptr().add(from).cast::<__m256i>());
                u64::from(_mm256_movemask_epi8(_mm256_cmpeq_epi8(load(a), load(b))) as u32)
            }
        };
        let zero_bytes = |from: usize| -> u64 {
            // SAFETY: as below.
            unsafe {
                let pixels = _mm256_loadu_si256(color_map.as_ptr().add(from).cast::<__m256i>());
                u64::from(_mm256_movemask_epi8(_mm256_cmpeq_epi8(pixels, _mm256_setzero_si256())) as u32)
            }
        };
        // `mark_rows` passes words whose loads are in bounds; two halves make the word.
        let half = |from: usize| {
            let starts = !equal(from, from - 1) & 0xffff_ffff;
            let same_as_above = equal(from, from - width) & !zero_bytes(from) & 0xffff_ffff;
            (starts, same_as_above)
        };
        let ((low_starts, low_same), (high_starts, high_same)) = (half(at), half(at + 32));
        (low_starts | (high_starts << 32), low_same | (high_same << 32))
    });
}

/// Marks every row of the map with `word(at)`, which returns the start and same-as-above bits
/// of the 64 pixels from index `at` of the map. It is called only where the pixels `at - 1` to
/// `at + 63` and `at - width` to `at - width + 63` are all in the map; the first row, and the
/// words that would read past the end of the map, are marked portably.
#[inline(always)]
fn mark_rows(color_map: &[u8], width: usize, masks: &mut RowMasks, word: impl Fn(usize) -> (u64, u64)) {
    let height = color_map.len() / width;
    if height > 0 {
        masks.mark_row_portably(color_map, width, 0, 0);
    }
    for y in 1..height {
        let row_words = y * masks.stride..(y + 1) * masks.stride;
        for word_index in 0..width.div_ceil(64) {
            let at = y * width + word_index * 64;
            if at + 64 > color_map.len() {
                masks.mark_row_portably(color_map, width, y, word_index * 64);
                break;
            }
            // `at >= width >= 1` and `at + 64 <= len`: the loads are in bounds. Pixels past the
            // row end are the next row's, and their bits are cleared below.
            let (starts, same_as_above) = word(at);
            masks.starts[row_words.start + word_index] = starts;
            masks.same_as_above[row_words.start + word_index] = same_as_above;
        }
        masks.starts[row_words.start] |= 1;
        clear_past_row_end(&mut masks.starts[row_words.clone()], width);
        clear_past_row_end(&mut masks.same_as_above[row_words], width);
    }
}
