//! The colour-map lookup with AVX2 gathers: eight cell indices computed in one vector, eight
//! table bytes fetched by one gather. Used when the processor has AVX2 (checked at run time).

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

use crate::classify::CellShifts;
use crate::threshold_table::GATHER_PADDING;

/// Classifies the first `8 * (len / 8)` pixels and returns how many were done.
///
/// `padded_cells` must be the table's cells followed by [`GATHER_PADDING`] bytes, and every index
/// `shifts` can produce must be a cell index; `color_map` and the planes have the same length.
pub(crate) fn classify_eight_at_a_time(
    (y_plane, u_plane, v_plane): (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    padded_cells: &[u8],
    color_map: &mut [u8],
) -> usize {
    assert!(is_x86_feature_detected!("avx2"), "AVX2 kernel called without AVX2");
    assert!(y_plane.len() == color_map.len() && u_plane.len() == color_map.len() && v_plane.len() == color_map.len());
    assert!(padded_cells.len() >= shifts.cell_count() + GATHER_PADDING);
    // SAFETY: AVX2 is present (checked above); the lengths checked above keep every access in bounds.
    unsafe { classify_avx2((y_plane, u_plane, v_plane), shifts, padded_cells, color_map) }
}

#[target_feature(enable = "avx2")]
unsafe fn classify_avx2(
    (y_plane, u_plane, v_plane): (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    padded_cells: &[u8],
    color_map: &mut [u8],
) -> usize {
    let count = |bits: u32| _mm_cvtsi32_si128(bits as i32);
    let (y_drop, u_drop, v_drop) = (count(shifts.y_drop), count(shifts.u_drop), count(shifts.v_drop));
    let (y_shift, u_shift) = (count(shifts.y_shift), count(shifts.u_shift));
    let low_byte = _mm256_set1_epi32(0xff);
    let first_dwords_of_lanes = _mm256_setr_epi32(0, 4, 0, 0, 0, 0, 0, 0);
    let whole = color_map.len() / 8 * 8;
    for start in (0..whole).step_by(8) {
        // SAFETY: `start + 8 <= len` for each plane and the colour map; each gather reads four bytes
        // at a cell index, and the table is padded by three bytes past its last cell.
        unsafe {
            let widen = |plane: &[u8]| _mm256_cvtepu8_epi32(_mm_loadl_epi64(plane.as_ptr().add(start).cast()));
            let (y, u, v) = (widen(y_plane), widen(u_plane), widen(v_plane));
            let index = _mm256_or_si256(
                _mm256_or_si256(
                    _mm256_sll_epi32(_mm256_srl_epi32(y, y_drop), y_shift),
                    _mm256_sll_epi32(_mm256_srl_epi32(u, u_drop), u_shift),
                ),
                _mm256_srl_epi32(v, v_drop),
            );
            let gathered = _mm256_i32gather_epi32::<1>(padded_cells.as_ptr().cast(), index);
            let classes = _mm256_and_si256(gathered, low_byte);
            let words = _mm256_packus_epi32(classes, classes);
            let bytes = _mm256_packus_epi16(words, words);
            let packed = _mm256_permutevar8x32_epi32(bytes, first_dwords_of_lanes);
            _mm_storel_epi64(color_map.as_mut_ptr().add(start).cast(), _mm256_castsi256_si128(packed));
        }
    }
    whole
}
