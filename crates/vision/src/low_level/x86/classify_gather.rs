//! The colour-map lookup with vector gathers: a vector of cell indices computed at once, the table
//! bytes fetched by one gather, sixty-four pixels a step (four gathers), with AVX-512. (AVX2's
//! eight-lane gathers took longer than plain loads, so the AVX2 level uses those,
//! `classify_loads::classify_avx2`; the figures are in `docs/low-level-speed.md`.)

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

use crate::low_level::cell_index::{CellShifts, check_lookup_arguments};
use crate::low_level::flat_marks::FlatMarks;
use crate::low_level::threshold_table::GATHER_PADDING;
use crate::low_level::x86::flat_marks_avx512::StepMarker;
use crate::low_level::x86::tokens::Avx512Token;

/// Classifies as many leading pixels as whole steps of sixty-four cover with AVX-512 gathers and
/// returns how many were done; the caller does the rest.
///
/// `padded_cells` must be the table's cells followed by [`GATHER_PADDING`] bytes, and every index
/// `shifts` can produce must be a cell index; `color_map` and the planes have the same length.
pub(crate) fn classify_avx512(
    token: Avx512Token,
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    padded_cells: &[u8],
    color_map: &mut [u8],
) -> usize {
    let _ = token;
    check_arguments(planes, shifts, padded_cells, color_map);
    // SAFETY: the token proves the kernel's features; the lengths checked above keep every access
    // in bounds.
    unsafe { classify_avx512_kernel(planes, shifts, padded_cells, color_map) }
}

/// Classifies the whole 64-pixel steps of `color_map` with AVX-512 and marks them into `marks` as it
/// goes (see [`classify_and_mark_avx512_kernel`]; `marks` is sized here), returning how many pixels
/// were done; `None`, and nothing done, for rows narrower than a step. The arguments are as
/// [`classify_avx512`]'s, and `width` the rows' width.
pub(crate) fn classify_and_mark(
    token: Avx512Token,
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    padded_cells: &[u8],
    color_map: &mut [u8],
    width: usize,
    marks: &mut FlatMarks,
) -> Option<usize> {
    let _ = token;
    check_arguments(planes, shifts, padded_cells, color_map);
    if width < 64 {
        return None;
    }
    marks.resize(color_map.len());
    // SAFETY: the token proves the features, and the rows are wide enough (checked above); the
    // lengths checked above keep every access in bounds, and the marks are sized for the map.
    Some(unsafe { classify_and_mark_avx512_kernel(planes, shifts, padded_cells, color_map, width, marks) })
}

/// Checks what every kernel relies on: planes as long as the colour map, and the table's cells
/// padded for the gathers' four-byte reads at every index the shifts can make.
fn check_arguments(planes: (&[u8], &[u8], &[u8]), shifts: CellShifts, padded_cells: &[u8], color_map: &[u8]) {
    check_lookup_arguments(planes, padded_cells, shifts.cell_count() + GATHER_PADDING, color_map);
}

/// The shift counts of `shifts` as vector shift operands: the Y, U and V drops, then the Y and U shifts.
#[inline(always)]
pub(crate) fn shift_operands(shifts: CellShifts) -> [__m128i; 5] {
    [shifts.y_drop, shifts.u_drop, shifts.v_drop, shifts.y_shift, shifts.u_shift].map(|bits| {
        // SAFETY: SSE2 is part of every x86-64 processor; the intrinsic touches no memory.
        unsafe { _mm_cvtsi32_si128(bits as i32) }
    })
}

/// The table lookup sixty-four pixels at a time, without widening the bytes: each 32-bit lane of the
/// loaded planes holds four pixels, and sub-pixel `k` of every lane has its cell index made by
/// rotating each plane's kept bits of byte `k` into their field and masking the field (rotations
/// and masks, no shuffles, which this processor runs on one port only). The four gathers' classes
/// are shifted back into bytes `k`, so the classes come out in pixel order.
#[derive(Clone, Copy)]
struct Avx512Lookup {
    /// Each plane's field mask, and for each sub-pixel the left rotation taking its kept bits
    /// (`8k + drop` up) to the field.
    fields: [(__m512i, [__m512i; 4]); 3],
    /// Each sub-pixel's byte offset in its lane.
    byte_shifts: [__m512i; 4],
}

impl Avx512Lookup {
    #[target_feature(enable = "avx512f")]
    fn new(shifts: CellShifts) -> Self {
        let CellShifts { y_drop, u_drop, v_drop, y_shift, u_shift } = shifts;
        let field_and_rotations = |drop: u32, shift: u32| {
            let field = _mm512_set1_epi32((0xff_i32 >> drop) << shift);
            let rotations: [__m512i; 4] =
                std::array::from_fn(|k| _mm512_set1_epi32((shift as i32 - 8 * k as i32 - drop as i32).rem_euclid(32)));
            (field, rotations)
        };
        Self {
            fields: [
                field_and_rotations(y_drop, y_shift),
                field_and_rotations(u_drop, u_shift),
                field_and_rotations(v_drop, 0),
            ],
            byte_shifts: std::array::from_fn(|k| _mm512_set1_epi32(8 * k as i32)),
        }
    }

    /// The classes of the 64 pixels of the planes from `start`.
    ///
    /// # Safety
    /// AVX-512 F must be present; each plane needs 64 bytes from `start`, and `padded_cells` three
    /// bytes past every cell index the shifts make.
    #[inline(always)]
    unsafe fn classes(
        &self,
        (y_plane, u_plane, v_plane): (&[u8], &[u8], &[u8]),
        start: usize,
        padded_cells: &[u8],
    ) -> __m512i {
        // `(a & b) | c`, bit by bit.
        const A_AND_B_OR_C: i32 = 0xea;
        let [(y_field, y_rotations), (u_field, u_rotations), (v_field, v_rotations)] = self.fields;
        // SAFETY: the caller guarantees the 64 bytes of each plane and the gathers' four bytes at a
        // cell index; the loads need no alignment.
        unsafe {
            let load = |plane: &[u8]| _mm512_loadu_si512(plane.as_ptr().add(start).cast());
            let (y, u, v) = (load(y_plane), load(u_plane), load(v_plane));
            let low_byte = _mm512_set1_epi32(0xff);
            let mut classes = _mm512_setzero_si512();
            for k in 0..4 {
                let v_bits = _mm512_and_si512(_mm512_rolv_epi32(v, v_rotations[k]), v_field);
                let uv_bits =
                    _mm512_ternarylogic_epi32::<A_AND_B_OR_C>(_mm512_rolv_epi32(u, u_rotations[k]), u_field, v_bits);
                let index =
                    _mm512_ternarylogic_epi32::<A_AND_B_OR_C>(_mm512_rolv_epi32(y, y_rotations[k]), y_field, uv_bits);
                let gathered = _mm512_i32gather_epi32::<1>(index, padded_cells.as_ptr().cast());
                // The low byte of each gathered word is the cell: into byte `k` of its lane.
                let byte_k = _mm512_sllv_epi32(low_byte, self.byte_shifts[k]);
                classes = _mm512_ternarylogic_epi32::<A_AND_B_OR_C>(
                    _mm512_sllv_epi32(gathered, self.byte_shifts[k]),
                    byte_k,
                    classes,
                );
            }
            classes
        }
    }
}

/// [`Avx512Lookup`] over the whole steps of the colour map.
#[target_feature(enable = "avx512f,avx512bw")]
unsafe fn classify_avx512_kernel(
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    padded_cells: &[u8],
    color_map: &mut [u8],
) -> usize {
    let lookup = Avx512Lookup::new(shifts);
    let whole = color_map.len() / 64 * 64;
    for start in (0..whole).step_by(64) {
        // SAFETY: `start + 64 <= len` for each plane (the caller's lengths) and the colour map; the
        // table is padded (the caller's contract); the store needs no alignment.
        unsafe {
            let classes = lookup.classes(planes, start, padded_cells);
            _mm512_storeu_si512(color_map.as_mut_ptr().add(start).cast(), classes);
        }
    }
    whole
}

/// As [`classify_avx512_kernel`], also marking each step's pixels in `marks` (sized for the map) by a
/// [`StepMarker`] as it goes.
#[target_feature(enable = "avx512f,avx512bw,avx512vbmi")]
unsafe fn classify_and_mark_avx512_kernel(
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    padded_cells: &[u8],
    color_map: &mut [u8],
    width: usize,
    marks: &mut FlatMarks,
) -> usize {
    assert!(width >= 64, "an earlier step must have written the pixels above");
    assert!(marks.starts.len() > color_map.len() / 64 && marks.same_as_above.len() == marks.starts.len());
    let lookup = Avx512Lookup::new(shifts);
    let mut marker = StepMarker::new();
    let whole = color_map.len() / 64 * 64;
    for start in (0..whole).step_by(64) {
        // SAFETY: as in `classify_avx512_kernel`; the marks have a word per step (checked above), and the
        // pixels `width` back, at or past 0, were stored by earlier steps (`width >= 64`).
        unsafe {
            let classes = lookup.classes(planes, start, padded_cells);
            _mm512_storeu_si512(color_map.as_mut_ptr().add(start).cast(), classes);
            marker.mark(classes, start, width, color_map, marks);
        }
    }
    whole
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::threshold_table::TableBits;

    #[test]
    fn every_kernel_agrees_with_the_cell_lookup() {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x9e37_79b9_7f4a_7c15);
        let table = crate::low_level::test_bytes::random_table(TableBits::new(4, 6, 6).unwrap(), 9, &mut next_byte);
        let shifts = CellShifts::new(table.bits());
        let mut plane = || (0..1000).map(|_| next_byte()).collect::<Vec<u8>>();
        let (y, u, v) = (plane(), plane(), plane());
        let planes = (&y[..], &u[..], &v[..]);
        let cells = table.padded_cells();
        let mut maps = Vec::new();
        if let Some(token) = Avx512Token::detect() {
            let mut color_map = vec![0xee; 1000];
            let done = classify_avx512(token, planes, shifts, cells, &mut color_map);
            maps.push(("avx512", done, color_map));
        } else {
            eprintln!("skipped: the AVX-512 gathers (this processor has no AVX-512)");
        }
        for (kernel, done, color_map) in maps {
            assert!(done > 1000 - 64, "{kernel} did {done}");
            for x in 0..done {
                assert_eq!(color_map[x], table.class_of(y[x], u[x], v[x]), "{kernel}, pixel {x}");
            }
            assert!(color_map[done..].iter().all(|&class| class == 0xee), "{kernel} wrote past its steps");
        }
    }
}
