//! The two widths of the vector segment loop's listed segment starts: a byte each for rows of at
//! most 255 pixels (the AIBO's 176 and 208), so that listing a mask word's starts is one add and
//! one store with no widening, and 16 bits each for wider rows.

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

use crate::low_level::x86::row_masks_compress::store_listed_places;

/// A segment start listed for the vector segment loop (a pixel of its row), or the row's width
/// after the row's last start.
pub(crate) trait SegmentStart: Copy + Into<usize> {
    /// The widest row whose pixels and width the type holds.
    const WIDEST_ROW: usize;

    /// A row's `width` (at most [`Self::WIDEST_ROW`]) as an entry.
    fn of_width(width: usize) -> Self;

    /// Stores the places of `word`'s set bits, compressed by the word from
    /// [`crate::low_level::x86::row_masks_compress::bit_places`] into `listed`, as pixels from `first_pixel` (a row's
    /// pixels, all below [`Self::WIDEST_ROW`]), at `starts[count..]`, which needs room for 64
    /// entries, or for the set bits and [`crate::low_level::row_masks::LISTING_SLACK`] more.
    ///
    /// # Safety
    /// AVX-512 F and BW must be present.
    unsafe fn store_places(listed: __m512i, word: u64, first_pixel: usize, starts: &mut [Self], count: usize);

    /// Sixteen entries from `first` as 32-bit lanes.
    ///
    /// # Safety
    /// AVX-512 F must be present, and sixteen entries from `first` in `starts`.
    unsafe fn sixteen_from(starts: &[Self], first: usize) -> __m512i;
}

impl SegmentStart for u8 {
    const WIDEST_ROW: usize = u8::MAX as usize;

    fn of_width(width: usize) -> u8 {
        u8::try_from(width).expect("a row of at most 255 pixels")
    }

    #[inline(always)]
    unsafe fn store_places(listed: __m512i, _word: u64, first_pixel: usize, starts: &mut [u8], count: usize) {
        assert!(count + 64 <= starts.len() && first_pixel < Self::WIDEST_ROW, "no room to list starts");
        // SAFETY: the features are present (this function's contract); 64 entries from `count` are
        // in the slice (checked above). The places and their pixel fit a byte, so the sums do not
        // wrap.
        unsafe {
            let pixels = _mm512_add_epi8(listed, _mm512_set1_epi8(first_pixel as u8 as i8));
            _mm512_storeu_si512(starts.as_mut_ptr().add(count).cast(), pixels);
        }
    }

    #[inline(always)]
    unsafe fn sixteen_from(starts: &[u8], first: usize) -> __m512i {
        // SAFETY: the features are present and the entries in the slice (this function's contract).
        unsafe { _mm512_cvtepu8_epi32(_mm_loadu_si128(starts.as_ptr().add(first).cast())) }
    }
}

impl SegmentStart for u16 {
    const WIDEST_ROW: usize = u16::MAX as usize;

    fn of_width(width: usize) -> u16 {
        u16::try_from(width).expect("a row of at most 65535 pixels")
    }

    #[inline(always)]
    unsafe fn store_places(listed: __m512i, word: u64, first_pixel: usize, starts: &mut [u16], count: usize) {
        // SAFETY: the features are present (this function's contract).
        unsafe { store_listed_places(listed, word, first_pixel, starts, count) }
    }

    #[inline(always)]
    unsafe fn sixteen_from(starts: &[u16], first: usize) -> __m512i {
        // SAFETY: the features are present and the entries in the slice (this function's contract).
        unsafe { _mm512_cvtepu16_epi32(_mm256_loadu_si256(starts.as_ptr().add(first).cast())) }
    }
}
