//! The colour-map lookup with plain loads: sixty-four cell indices a step made 16 bits wide in
//! vectors and stored, then each table byte fetched by a scalar load, eight packed to a word. AMD's
//! processors run a vector gather as microcode, about a cycle a lane, where they take three loads
//! a cycle; there this lookup takes less time than the gathers (`classify_gather`), so AMD's
//! processors use it (`classify` decides; the figures are in `docs/low-level-speed.md`).

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

use crate::low_level::cell_index::{CellShifts, check_lookup_arguments};
use crate::low_level::flat_marks::FlatMarks;
use crate::low_level::table_lookup::classify_scalar;
use crate::low_level::threshold_table::ThresholdTable;
use crate::low_level::x86::classify_gather::shift_operands;
use crate::low_level::x86::flat_marks_avx512::StepMarker;
use crate::low_level::x86::tokens::{Avx2Token, Avx512Token};

/// The most cells whose indices fit the 16 bits this lookup stores.
const MAX_CELLS: usize = 1 << 16;

/// Sixty-four 16-bit cell indices, aligned to a cache line.
#[repr(C, align(64))]
#[derive(Clone, Copy)]
struct StepIndices([u16; 64]);

/// Classifies as many leading pixels as whole steps of 64 cover and returns how many were done;
/// `None`, and nothing done, for tables of more than 2^16 cells. `cells` must hold every index
/// `shifts` can make, and the planes be as long as `color_map`.
pub(crate) fn classify(
    token: Avx512Token,
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    cells: &[u8],
    color_map: &mut [u8],
) -> Option<usize> {
    // A cell at every index the shifts can make.
    check_lookup_arguments(planes, cells, shifts.cell_count(), color_map);
    let _ = token;
    if shifts.cell_count() > MAX_CELLS {
        return None;
    }
    // SAFETY: the token proves the features; the lengths and the table are checked above.
    Some(unsafe { classify_avx512(planes, shifts, cells, color_map) })
}

/// As [`classify`] at the AVX2 level: the indices made sixteen a vector; returns how many pixels
/// were done (whole steps of 64), and the rest, or the whole map for tables of more than 2^16
/// cells, by the portable lookup compiled for AVX2.
pub(crate) fn classify_avx2(
    token: Avx2Token,
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    table: &ThresholdTable,
    color_map: &mut [u8],
) -> usize {
    let _ = token;
    check_lookup_arguments(planes, table.cells(), shifts.cell_count(), color_map);
    // SAFETY: the token proves AVX2; the lengths and the table are checked above.
    unsafe { classify_avx2_kernel(planes, shifts, table, color_map) };
    color_map.len()
}

/// [`classify_avx2`]'s body.
///
/// # Safety
/// AVX2 must be present, the planes as long as the map, and every index the shifts make a cell.
#[target_feature(enable = "avx2,bmi1,bmi2")]
unsafe fn classify_avx2_kernel(
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    table: &ThresholdTable,
    color_map: &mut [u8],
) {
    let done = if shifts.cell_count() > MAX_CELLS {
        0
    } else {
        let (y_plane, u_plane, v_plane) = planes;
        let [y_drop, u_drop, v_drop, y_shift, u_shift] = shift_operands(shifts);
        // The indices of the step from `start`, 16 a vector.
        let make_indices = |start: usize, indices: &mut StepIndices| {
            for quarter in 0..4 {
                let at = start + 16 * quarter;
                // SAFETY: `at + 16 <= len` for each plane (the caller's lengths); the store is
                // within the aligned indices.
                unsafe {
                    let widen = |plane: &[u8]| _mm256_cvtepu8_epi16(_mm_loadu_si128(plane.as_ptr().add(at).cast()));
                    let (y, u, v) = (widen(y_plane), widen(u_plane), widen(v_plane));
                    let index = _mm256_or_si256(
                        _mm256_or_si256(
                            _mm256_sll_epi16(_mm256_srl_epi16(y, y_drop), y_shift),
                            _mm256_sll_epi16(_mm256_srl_epi16(u, u_drop), u_shift),
                        ),
                        _mm256_srl_epi16(v, v_drop),
                    );
                    _mm256_store_si256(indices.0.as_mut_ptr().add(16 * quarter).cast(), index);
                }
            }
        };
        // SAFETY: every index the shifts make is a cell (this function's contract), below 2^16.
        unsafe { look_up_steps(make_indices, table.cells(), color_map) }
    };
    let (y, u, v) = planes;
    classify_scalar((&y[done..], &u[done..], &v[done..]), shifts, table, &mut color_map[done..]);
}

/// As [`classify`], then marks the steps done into `marks` (sized here) as the gathers' marking
/// kernel does while it classifies (see [`StepMarker`]); `None`, and nothing done, also for rows
/// narrower than a step.
pub(crate) fn classify_and_mark(
    token: Avx512Token,
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    cells: &[u8],
    color_map: &mut [u8],
    width: usize,
    marks: &mut FlatMarks,
) -> Option<usize> {
    if width < 64 {
        return None;
    }
    let done = classify(token, planes, shifts, cells, color_map)?;
    marks.resize(color_map.len());
    // SAFETY: the token proves the features; the marks are sized for the map, and the rows wide
    // enough.
    unsafe { mark_avx512(&color_map[..done], width, marks) };
    Some(done)
}

/// The lookup over the whole steps of the map; returns how many pixels it did. Each step's
/// indices are made a step ahead, so that their loads find the stores done.
///
/// # Safety
/// AVX-512 F and BW must be present, the planes as long as the map, and every index the shifts
/// make below `cells.len()` and 2^16.
#[target_feature(enable = "avx512f,avx512bw")]
unsafe fn classify_avx512(
    (y_plane, u_plane, v_plane): (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    cells: &[u8],
    color_map: &mut [u8],
) -> usize {
    let [y_drop, u_drop, v_drop, y_shift, u_shift] = shift_operands(shifts);
    // The indices of the step from `start`, 32 a vector.
    let make_indices = |start: usize, indices: &mut StepIndices| {
        for half in 0..2 {
            let at = start + 32 * half;
            // SAFETY: `at + 32 <= len` for each plane (the caller's lengths); the store is within
            // the aligned indices.
            unsafe {
                let widen = |plane: &[u8]| _mm512_cvtepu8_epi16(_mm256_loadu_si256(plane.as_ptr().add(at).cast()));
                let (y, u, v) = (widen(y_plane), widen(u_plane), widen(v_plane));
                let index = _mm512_or_si512(
                    _mm512_or_si512(
                        _mm512_sll_epi16(_mm512_srl_epi16(y, y_drop), y_shift),
                        _mm512_sll_epi16(_mm512_srl_epi16(u, u_drop), u_shift),
                    ),
                    _mm512_srl_epi16(v, v_drop),
                );
                _mm512_store_si512(indices.0.as_mut_ptr().add(32 * half).cast(), index);
            }
        }
    };
    // SAFETY: as this function's contract.
    unsafe { look_up_steps(make_indices, cells, color_map) }
}

/// The steps of the lookup over the whole steps of the map, each step's indices made by
/// `make_indices` (for the pixels from its first argument) a step ahead, so that their loads find
/// the stores done; returns how many pixels were done.
///
/// # Safety
/// Every index `make_indices` makes must be a cell of `cells`, and it must be callable for every
/// step of the map.
#[inline(always)]
unsafe fn look_up_steps(make_indices: impl Fn(usize, &mut StepIndices), cells: &[u8], color_map: &mut [u8]) -> usize {
    let whole = color_map.len() / 64 * 64;
    if whole == 0 {
        return 0;
    }
    // Two steps a turn, so that which buffer holds the current step's indices is fixed in the
    // code: chosen step by step, the buffers' addresses took a conditional move each.
    let [mut even, mut odd] = [StepIndices([0; 64]); 2];
    make_indices(0, &mut even);
    for start in (0..whole).step_by(128) {
        if start + 64 < whole {
            make_indices(start + 64, &mut odd);
        }
        // SAFETY: as this function's contract.
        unsafe { look_up(&even, cells, &mut color_map[start..start + 64]) };
        if start + 64 == whole {
            break;
        }
        if start + 128 < whole {
            make_indices(start + 128, &mut even);
        }
        // SAFETY: as above.
        unsafe { look_up(&odd, cells, &mut color_map[start + 64..start + 128]) };
    }
    whole
}

/// Writes the classes of a step's 64 `indices` to `classes`, the table bytes fetched by scalar
/// loads, eight packed to a word: in pairs, then pairs of pairs. Packed one byte after another (a
/// chain of seven `or`s, which the compiler put after all eight loads), the lookup took about a
/// tenth longer on the test machine.
///
/// # Safety
/// Every index must be a cell of `cells`.
#[inline(always)]
unsafe fn look_up(indices: &StepIndices, cells: &[u8], classes: &mut [u8]) {
    // The indices are read back from memory. Seeing through the stores, the compiler would move
    // each out of its vector instead, which takes two operations a pixel.
    // SAFETY: the instruction is empty.
    unsafe { std::arch::asm!("/* {0} */", in(reg) indices.0.as_ptr(), options(nostack, preserves_flags)) };
    let classes: &mut [u8; 64] = classes.try_into().expect("a step's classes");
    for (word, eight) in classes.chunks_exact_mut(8).zip(indices.0.chunks_exact(8)) {
        // SAFETY: every index is a cell (this function's contract).
        let class = |k: usize| u64::from(unsafe { *cells.get_unchecked(usize::from(eight[k])) });
        let pair = |k: usize| class(k) << (8 * k) | class(k + 1) << (8 * k + 8);
        let packed = (pair(0) | pair(2)) | (pair(4) | pair(6));
        word.copy_from_slice(&packed.to_le_bytes());
    }
}

/// Marks the steps of `color_map` (whole steps) into `marks`, one [`StepMarker`] step at a time.
///
/// # Safety
/// AVX-512 F, BW and VBMI must be present.
#[target_feature(enable = "avx512f,avx512bw,avx512vbmi")]
unsafe fn mark_avx512(color_map: &[u8], width: usize, marks: &mut FlatMarks) {
    assert!(width >= 64 && color_map.len().is_multiple_of(64));
    assert!(marks.starts.len() >= color_map.len() / 64 && marks.same_as_above.len() == marks.starts.len());
    let mut marker = StepMarker::new();
    for start in (0..color_map.len()).step_by(64) {
        // SAFETY: `start + 64 <= len`; the marks have a word per step and the pixels `width` back
        // are in the map (checked above).
        unsafe {
            let classes = _mm512_loadu_si512(color_map.as_ptr().add(start).cast());
            marker.mark(classes, start, width, color_map, marks);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::threshold_table::TableBits;

    #[test]
    fn the_loads_agree_with_the_cell_lookup_for_tables_of_up_to_sixteen_bits() {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x3c6e_f372_fe94_f82b);
        for (y_bits, u_bits, v_bits) in [(4, 6, 6), (5, 5, 6), (2, 3, 1), (8, 8, 8)] {
            let table = crate::low_level::test_bytes::random_table(
                TableBits::new(y_bits, u_bits, v_bits).unwrap(),
                9,
                &mut next_byte,
            );
            let shifts = CellShifts::new(table.bits());
            for pixel_count in [0, 63, 64, 65, 1000] {
                let mut plane = || (0..pixel_count).map(|_| next_byte()).collect::<Vec<u8>>();
                let (y, u, v) = (plane(), plane(), plane());
                let mut color_map = vec![0xee; pixel_count];
                let Some(token) = Avx512Token::detect() else { continue };
                let Some(done) = classify(token, (&y, &u, &v), shifts, table.cells(), &mut color_map) else {
                    assert!(table.cells().len() > MAX_CELLS, "bits {y_bits},{u_bits},{v_bits}");
                    continue;
                };
                assert_eq!(done, pixel_count / 64 * 64);
                for x in 0..done {
                    assert_eq!(
                        color_map[x],
                        table.class_of(y[x], u[x], v[x]),
                        "bits {y_bits},{u_bits},{v_bits}, pixel {x}"
                    );
                }
                assert!(color_map[done..].iter().all(|&class| class == 0xee), "wrote past its steps");
            }
        }
        if Avx512Token::detect().is_none() {
            eprintln!("skipped: the AVX-512 loads (this processor has no AVX-512)");
        }
    }
}
