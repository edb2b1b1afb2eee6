//! Region extraction at the AVX2 level: the portable extraction's order and results, each region's
//! running totals one 32-byte vector (the pixel sums, the area and the chain's head, the box with
//! its left column and top row stored flipped), so that adding a run to them is one add, one
//! unsigned maximum and two blends instead of a field at a time.

use std::arch::x86_64::*;

use crate::low_level::region::{MinAreas, Region, pixel_index_sums};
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
        let run = runs[index];
        let (sum_x, sum_y) = pixel_index_sums(&run);
        let right = run.x + run.width - 1;
        let box_fields = u64::from(!run.x) | u64::from(right) << 16 | u64::from(run.y) << 32 | u64::from(!run.y) << 48;
        let area_and_head = u64::from(run.width) | (index as u64) << 32;
        let added = _mm256_set_epi64x(box_fields as i64, area_and_head as i64, sum_y as i64, sum_x as i64);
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
