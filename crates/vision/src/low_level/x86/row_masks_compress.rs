//! Listing a row's set bits with the AVX-512 compress of bytes (VBMI2): the places of a word's set
//! bits compressed from a vector of all 64 places, widened and offset to pixels.

use std::arch::x86_64::*;

use crate::low_level::row_masks::LISTING_SLACK;
#[cfg(test)]
use crate::low_level::x86::tokens::Avx512Token;

/// [`list_set_bits_kernel`] called alone (for its test: the kernels inline it).
#[cfg(test)]
pub(crate) fn list_set_bits(token: Avx512Token, words: &[u64], pixels: &mut [u16]) -> usize {
    let _ = token;
    // SAFETY: the token proves the features.
    unsafe { list_set_bits_kernel(words, pixels) }
}

/// [`crate::low_level::row_masks::list_set_bits`] a word at a time with the AVX-512 compress of bytes (VBMI2), which needs no
/// branch per bit: the set bits' places in the word ([`bit_places`] compressed), widened and
/// offset by [`store_listed_places`]. One byte compress a word instead of two of 16-bit lanes: a
/// compress is slow on AMD's processors, and holds up the other vector operations meanwhile. `pixels` must have room for the set bits and [`LISTING_SLACK`] more.
#[target_feature(enable = "popcnt,avx512f,avx512bw,avx512vbmi2")]
#[inline]
pub(crate) fn list_set_bits_kernel(words: &[u64], pixels: &mut [u16]) -> usize {
    let places = bit_places();
    let mut count = 0;
    for (word_index, &word) in words.iter().enumerate() {
        // SAFETY: the features are present (this function's).
        unsafe { store_listed_places(_mm512_maskz_compress_epi8(word, places), word, 64 * word_index, pixels, count) };
        count += word.count_ones() as usize;
    }
    count
}

/// The places 0 to 63 of a word's bits, one a byte, to be compressed by the word.
#[target_feature(enable = "avx512f")]
#[inline]
pub(crate) fn bit_places() -> __m512i {
    _mm512_set_epi8(
        63, 62, 61, 60, 59, 58, 57, 56, 55, 54, 53, 52, 51, 50, 49, 48, 47, 46, 45, 44, 43, 42, 41, 40, 39, 38, 37, 36,
        35, 34, 33, 32, 31, 30, 29, 28, 27, 26, 25, 24, 23, 22, 21, 20, 19, 18, 17, 16, 15, 14, 13, 12, 11, 10, 9, 8,
        7, 6, 5, 4, 3, 2, 1, 0,
    )
}

/// Stores the places of `word`'s set bits, compressed by the word from [`bit_places`] into
/// `listed`, as pixels from `first_pixel`, at `pixels[count..]`: 32 lanes of 16 bits, and 32 more
/// for a word of more than 32 set bits. Pixels reach 65535: the lanes' sums wrap as 16-bit values.
///
/// # Safety
/// AVX-512 F and BW must be present.
#[inline(always)]
pub(crate) unsafe fn store_listed_places(
    listed: __m512i,
    word: u64,
    first_pixel: usize,
    pixels: &mut [u16],
    count: usize,
) {
    let set_bits = word.count_ones() as usize;
    assert!(count + set_bits.min(32) + LISTING_SLACK <= pixels.len(), "no room to list set bits");
    // SAFETY: the features are present (the caller's contract); 32 entries from `count` are in
    // bounds, and from `count + 32` where more than 32 bits are set (checked just above); the
    // stores need no alignment.
    unsafe {
        let first_pixel = _mm512_set1_epi16(first_pixel as u16 as i16);
        let low = _mm512_add_epi16(_mm512_cvtepu8_epi16(_mm512_castsi512_si256(listed)), first_pixel);
        _mm512_storeu_si512(pixels.as_mut_ptr().add(count).cast(), low);
        if set_bits > 32 {
            let high = _mm512_add_epi16(_mm512_cvtepu8_epi16(_mm512_extracti64x4_epi64::<1>(listed)), first_pixel);
            _mm512_storeu_si512(pixels.as_mut_ptr().add(count + 32).cast(), high);
        }
    }
}
