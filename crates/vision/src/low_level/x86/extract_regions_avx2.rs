//! Region extraction at the AVX2 level: the portable extraction's order and results, each region's
//! running totals one 32-byte vector (the pixel sums, the area and the chain's head, the box with
//! its left column and top row stored flipped), so that adding a run to them is one add, one
//! unsigned maximum and two blends instead of a field at a time.

use std::arch::x86_64::*;

use crate::low_level::region::{MinAreas, Region};
use crate::low_level::runs::{NO_RUN, Run};
use crate::low_level::union_find::root_in_order;
use crate::low_level::x86::tokens::Avx2Token;

/// The box's 64 bits of a record (left column, right column, bottom row, top row, 16 bits each)
/// with the fields stored flipped set: the left column and the top row. Flipped, a smaller left
/// column or top row is a larger value, so the whole box grows by an unsigned maximum.
const FLIPPED_BOX_FIELDS: u64 = 0xffff_0000_0000_ffff;

/// A region's totals as it is built, at its root run's index: the sum of its pixels' columns, of
/// their rows, its area (low half) and the head of its chain of runs (high half), and its box
/// (see [`FLIPPED_BOX_FIELDS`]); the first 32 bytes of its [`Region`] once the box is flipped back.
#[repr(C, align(32))]
#[derive(Debug, Clone, Copy, Default)]
struct Record([u64; 4]);

/// Scratch space of the extraction, reused from frame to frame: a record per run (only the roots'
/// are read) and the roots in row order.
#[derive(Debug, Clone, Default)]
pub(crate) struct ExtractScratch {
    records: Vec<Record>,
    roots: Vec<u32>,
}

/// As the portable extraction (`extract_regions_portably`): each run added to its root's record
/// and pointed at its root, every non-background run chained, and the regions of at least their
/// colour's least area listed in the order of their roots.
pub(crate) fn extract(
    token: Avx2Token,
    runs: &mut [Run],
    scratch: &mut ExtractScratch,
    min_areas: &MinAreas,
    regions: &mut Vec<Region>,
) {
    let _ = token;
    regions.clear();
    if scratch.records.len() < runs.len() {
        scratch.records.resize(runs.len(), Record::default());
        scratch.roots.resize(runs.len(), 0);
    }
    // SAFETY: the token proves the features; the scratch has a record and a root entry per run.
    let root_count = unsafe { add_runs(runs, &mut scratch.records[..runs.len()], &mut scratch.roots[..runs.len()]) };
    for &root in &scratch.roots[..root_count] {
        let record = scratch.records[root as usize].0;
        let (area, first_run) = (record[2] as u32, (record[2] >> 32) as u32);
        let color = runs[root as usize].color;
        if area >= min_areas[usize::from(color)] {
            let box_fields = record[3] ^ FLIPPED_BOX_FIELDS;
            let field = |k: u32| (box_fields >> (16 * k)) as u16;
            let (x1, x2, y2, y1) = (field(0), field(1), field(2), field(3));
            regions.push(Region {
                sum_x: record[0],
                sum_y: record[1],
                area,
                first_run,
                x1,
                x2,
                y2,
                y1,
                last_run: root,
                color,
            });
        }
    }
}

/// Adds every run to its root's record, points it at its root and chains it; lists the roots in
/// `roots` and returns how many there are. A run's own record is started over before its root's is
/// read: only roots' records are read, so a root finds its record empty without a branch (whether
/// a run starts a region follows the frame's noise, which no branch predicts).
///
/// # Safety
/// AVX2 must be present; `records` and `roots` have an entry per run.
#[target_feature(enable = "avx2,bmi1,bmi2")]
unsafe fn add_runs(runs: &mut [Run], records: &mut [Record], roots: &mut [u32]) -> usize {
    assert!(records.len() == runs.len() && roots.len() == runs.len());
    // The record of no runs yet: nothing summed, an empty chain, and a box that any run's maximum
    // replaces.
    let empty = _mm256_set_epi64x(0, (u64::from(NO_RUN) << 32) as i64, 0, 0);
    let mut root_count = 0;
    for index in 0..runs.len() {
        let Some(root) = root_in_order(runs, index) else { continue };
        // SAFETY: AVX2 is present (this function's contract); the load reads the run.
        let added = unsafe { added_totals(_mm_loadu_si128((&raw const runs[index]).cast()), index as u32) };
        let own: *mut Record = &mut records[index];
        let at_root: *mut Record = &mut records[root as usize];
        // SAFETY: both point at records of the slice, 32-byte aligned.
        let record = unsafe {
            _mm256_store_si256(own.cast(), empty);
            _mm256_load_si256(at_root.cast())
        };
        let sums = _mm256_add_epi64(record, added);
        let widest = _mm256_max_epu16(record, added);
        // Sums and area from the adds, the head from the run, the box from the maximum.
        let grown = _mm256_blend_epi32::<0b1100_0000>(_mm256_blend_epi32::<0b0010_0000>(sums, added), widest);
        // SAFETY: as above.
        unsafe { _mm256_store_si256(at_root.cast(), grown) };
        runs[index].next = _mm256_extract_epi32::<5>(record) as u32;
        runs[index].parent = root;
        roots[root_count] = index as u32;
        root_count += usize::from(root == index as u32);
    }
    root_count
}

/// What a run adds to its region's record (see [`Record`]), from the run's 16 bytes and its index:
/// its pixel sums, area, index as the chain's head and box (flipped), made in vector registers by
/// byte shuffles and two multiplies rather than field by field (AVX2, its target feature).
#[target_feature(enable = "avx2")]
#[inline]
fn added_totals(run: __m128i, index: u32) -> __m256i {
    // The run's bytes: column 0-1, row 2-3, width 4-5, colour 6, parent 8-11, next 12-15; -1
    // picks a zero.
    const WIDTHS: [i8; 16] = [4, 5, -1, -1, -1, -1, -1, -1, 4, 5, -1, -1, -1, -1, -1, -1];
    const COLUMN_AND_ROW: [i8; 16] = [0, 1, -1, -1, -1, -1, -1, -1, 2, 3, -1, -1, -1, -1, -1, -1];
    const WIDTH: [i8; 16] = [4, 5, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1];
    const WIDTH_AND_BOX: [i8; 16] = [4, 5, -1, -1, -1, -1, -1, -1, 0, 1, 0, 1, 2, 3, 2, 3];
    const WIDTH_AT_RIGHT: [i8; 16] = [-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 4, 5, -1, -1, -1, -1];
    // SAFETY: each load reads a 16-byte array.
    let pick = |bytes: &[i8; 16]| unsafe { _mm_shuffle_epi8(run, _mm_loadu_si128(bytes.as_ptr().cast())) };
    let widths = pick(&WIDTHS);
    let width_less_one = _mm_sub_epi32(pick(&WIDTH), _mm_setr_epi32(1, 0, 0, 0));
    // The sums of the pixels' columns (`width * x + width * (width - 1) / 2`) and rows.
    let sums = _mm_add_epi64(
        _mm_mul_epu32(widths, pick(&COLUMN_AND_ROW)),
        _mm_srli_epi64::<1>(_mm_mul_epu32(widths, width_less_one)),
    );
    // The width, no head yet, and the box's column twice and row twice; then the left column and
    // top row flipped and the width less one added to the right column.
    let flipped = _mm_xor_si128(pick(&WIDTH_AND_BOX), _mm_setr_epi16(0, 0, 0, 0, -1, 0, 0, -1));
    let boxed = _mm_add_epi16(_mm_add_epi16(flipped, pick(&WIDTH_AT_RIGHT)), _mm_setr_epi16(0, 0, 0, 0, 0, -1, 0, 0));
    let area_and_head = _mm_insert_epi32::<1>(boxed, index as i32);
    _mm256_set_m128i(area_and_head, sums)
}
