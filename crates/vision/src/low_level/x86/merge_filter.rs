//! The merging's candidate filter with AVX-512 BW: 32 candidates' left edges and top rows tested
//! against a keeper's reach at once.

use std::arch::x86_64::*;

use crate::low_level::merge_passes::FILTER_WIDTH;
use crate::low_level::merge_reach::Reach;
use crate::low_level::x86::tokens::Avx512Token;

/// The regions among `lefts` and `tops` (as bits) whose left edge and top row are within
/// `reach`, by two compares of 32 lanes.
#[inline(always)]
pub(crate) fn within(
    token: Avx512Token,
    lefts: &[u16; FILTER_WIDTH],
    tops: &[u16; FILTER_WIDTH],
    reach: &Reach,
) -> u32 {
    let _ = token;
    // SAFETY: the token proves the features.
    unsafe { within_kernel(lefts, tops, reach) }
}

/// [`within`]'s body.
#[target_feature(enable = "avx512f,avx512bw")]
#[inline]
unsafe fn within_kernel(lefts: &[u16; FILTER_WIDTH], tops: &[u16; FILTER_WIDTH], reach: &Reach) -> u32 {
    const { assert!(FILTER_WIDTH == 32) };
    // SAFETY: 64 bytes from each array of 32 entries.
    let (lefts, tops) =
        unsafe { (_mm512_loadu_si512(lefts.as_ptr().cast()), _mm512_loadu_si512(tops.as_ptr().cast())) };
    let left_offsets = _mm512_sub_epi16(lefts, _mm512_set1_epi16(reach.lowest_left as i16));
    let top_offsets = _mm512_sub_epi16(tops, _mm512_set1_epi16(reach.lowest_top as i16));
    let left_in = _mm512_cmple_epu16_mask(left_offsets, _mm512_set1_epi16(reach.left_span as i16));
    _mm512_mask_cmple_epu16_mask(left_in, top_offsets, _mm512_set1_epi16(reach.top_span as i16))
}
