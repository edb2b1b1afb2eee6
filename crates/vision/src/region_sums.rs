//! Region extraction with AVX-512, in two steps per block of runs. First, sixteen runs at a time,
//! as vectors: each run's statistics laid out as a region record, and each root run given its
//! region (numbered in the order of the roots) with a fresh record. Then, run by run, each run's
//! region is its parent's, and its record is added to the region's with one load, four vector
//! operations and one store: nothing in that loop depends on whether a run is a root, so nothing
//! branches on the frame's noise. Last, sixteen records at a time, the regions of at least their
//! colour's least area are listed.

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

use crate::{MinAreas, NO_RUN, Region, Run};

/// Runs whose records are made before they are added: small enough to stay in the first-level cache.
const BLOCK: usize = 64;

/// Runs a vector step takes.
const LANES: usize = 16;

/// Records written past the last region when a group's fresh records are laid out: one, then
/// [`LANES`] from the next pair's start.
const FRESH_SLACK: usize = LANES + 1;

/// The most runs the vector extraction takes: their regions' byte offsets (32 bytes a record, a
/// region at most per run) must fit 32 bits.
pub(crate) const MAX_VECTOR_RUNS: usize = 1 << 26;

/// A region's statistics while its runs are added (or one run's, to be added), laid out for the
/// vector operations: the sums and the area are added (the area as the low half of a 64-bit lane
/// whose high half, the first run of the region's chain, is replaced by the run added), and the
/// box's 16-bit fields are kept by an unsigned maximum, the left column and the top row flipped so
/// that their minimums become maximums. The bottom row is a maximum because runs arrive in row
/// order. A fresh record is all zero but for its first run, which is none: the root that takes it
/// ends the chain. The chain is built backwards so that each run's link is stored in its own
/// slot, not its predecessor's.
#[repr(C, align(32))]
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct RegionSums {
    sum_x: u64,
    sum_y: u64,
    area: u32,
    first_run: u32,
    flipped_x1: u16,
    x2: u16,
    y2: u16,
    flipped_y1: u16,
}

/// Scratch space of the vector extraction, reused from frame to frame.
#[derive(Debug, Clone, Default)]
pub(crate) struct SumsScratch {
    /// In pairs: one record per region, at least [`FRESH_SLACK`] more, then the one all background
    /// runs share (the last).
    sums: Vec<RecordPair>,
    /// The root run of each region, then [`FRESH_SLACK`] more.
    roots: Vec<u32>,
    /// The colour of each region, then [`FRESH_SLACK`] more.
    colors: Vec<u32>,
    /// The records of one block's runs, in pairs.
    block: Vec<RecordPair>,
}

/// Two records, aligned to a cache line, so that vector stores of two records never split one.
#[repr(C, align(64))]
#[derive(Debug, Clone, Copy, Default)]
struct RecordPair([RegionSums; 2]);

/// The records of `pairs`, in order.
fn records(pairs: &mut [RecordPair]) -> &mut [RegionSums] {
    // SAFETY: a pair is two records and nothing else (`repr(C)`, 64 bytes).
    unsafe { std::slice::from_raw_parts_mut(pairs.as_mut_ptr().cast(), 2 * pairs.len()) }
}

/// Whether this processor can run [`extract_with_vectors`].
pub(crate) fn vectors_available() -> bool {
    is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("avx512bw") && is_x86_feature_detected!("popcnt")
}

/// As [`crate::extract_regions_of_least_area`], on a processor with AVX-512 F and BW and POPCNT (see
/// [`vectors_available`]).
pub(crate) fn extract_with_vectors(
    runs: &mut [Run],
    region_of_run: &mut Vec<u32>,
    scratch: &mut SumsScratch,
    min_areas: &MinAreas,
    regions: &mut Vec<Region>,
) {
    assert!(vectors_available(), "vector region extraction on a processor without AVX-512");
    assert!(runs.len() <= MAX_VECTOR_RUNS, "too many runs for the vector extraction");
    regions.clear();
    let run_count = runs.len();
    if run_count == 0 {
        return;
    }
    if region_of_run.len() < run_count {
        region_of_run.resize(run_count, 0);
    }
    scratch.sums.resize((run_count + FRESH_SLACK + 1).div_ceil(2), RecordPair::default());
    let background = records(&mut scratch.sums).len() - 1;
    // Background runs are roots too, sharing this record, whose first run stays none (their own
    // records name none, not themselves), so that no background run is chained.
    records(&mut scratch.sums)[background] = RegionSums { first_run: NO_RUN, ..RegionSums::default() };
    scratch.roots.resize(run_count + FRESH_SLACK, 0);
    scratch.colors.resize(run_count + FRESH_SLACK, 0);
    scratch.block.resize(BLOCK / 2, RecordPair::default());
    // SAFETY: the features are present (checked above) and the buffers have the sizes needed.
    let region_count = unsafe { add_all_runs(runs, region_of_run, scratch) };
    // SAFETY: as above; the roots and colours have an entry per region.
    unsafe {
        let records = &records(&mut scratch.sums)[..region_count];
        list_regions(records, &scratch.roots, &scratch.colors, min_areas, regions);
    }
}

/// Replaces `regions` with a region per record of at least its colour's least area, given each
/// region's root and colour: a record is the first 32 bytes of its region with the left column and
/// top row flipped back. Sixteen records at a time, their areas and their colours' least areas are
/// gathered and compared, and only the kept regions are written (on a noisy frame, one in fifteen).
///
/// # Safety
/// AVX2 and AVX-512 F must be present; `roots` and `colors` need an entry per record.
#[target_feature(enable = "avx2,avx512f")]
unsafe fn list_regions(
    sums: &[RegionSums],
    roots: &[u32],
    colors: &[u32],
    min_areas: &MinAreas,
    regions: &mut Vec<Region>,
) {
    const {
        use std::mem::offset_of;
        assert!(offset_of!(Region, sum_x) == 0 && offset_of!(Region, sum_y) == 8 && offset_of!(Region, area) == 16);
        assert!(offset_of!(Region, first_run) == 20 && offset_of!(Region, x1) == 24 && offset_of!(Region, x2) == 26);
        assert!(offset_of!(Region, y2) == 28 && offset_of!(Region, y1) == 30 && offset_of!(Region, last_run) == 32);
        assert!(offset_of!(Region, color) == 36 && size_of::<Region>() == 40);
        assert!(offset_of!(RegionSums, area) == 16);
    }
    assert!(roots.len() >= sums.len() && colors.len() >= sums.len());
    regions.clear();
    regions.reserve(sums.len());
    let flip = _mm256_setr_epi32(0, 0, 0, 0, 0, 0, 0xffff, 0xffff_0000u32 as i32);
    // The 32-bit word of each of sixteen records' area, from the first record.
    let area_words = _mm512_setr_epi32(4, 12, 20, 28, 36, 44, 52, 60, 68, 76, 84, 92, 100, 108, 116, 124);
    // SAFETY: the table has 256 entries.
    let first_least = unsafe { _mm512_loadu_si512(min_areas.as_ptr().cast()) };
    let out = regions.as_mut_ptr();
    let mut kept = 0;
    for first in (0..sums.len()).step_by(LANES) {
        let present = (sums.len() - first).min(LANES);
        let valid: __mmask16 = if present == LANES { u16::MAX } else { (1 << present) - 1 };
        // SAFETY: the valid lanes are records `first..first + present`, and their colours (checked
        // above); colours are bytes, so their least areas are within the table.
        let mut keep = unsafe {
            let zero = _mm512_setzero_si512();
            let base = sums.as_ptr().add(first).cast::<i32>();
            let areas = _mm512_mask_i32gather_epi32::<4>(zero, valid, area_words, base);
            let colors = _mm512_maskz_loadu_epi32(valid, colors.as_ptr().add(first).cast());
            // The first sixteen colours' least areas from a register; others gathered.
            let least = if _mm512_mask_cmpge_epu32_mask(valid, colors, _mm512_set1_epi32(16)) == 0 {
                _mm512_permutexvar_epi32(colors, first_least)
            } else {
                let colors = _mm512_and_si512(colors, _mm512_set1_epi32(0xff));
                _mm512_mask_i32gather_epi32::<4>(zero, valid, colors, min_areas.as_ptr().cast())
            };
            _mm512_mask_cmpge_epu32_mask(valid, areas, least)
        };
        while keep != 0 {
            let index = first + keep.trailing_zeros() as usize;
            keep &= keep - 1;
            // SAFETY: the records are 32-byte aligned; `regions` has room for `sums.len()`
            // regions, and each kept region's 40 bytes are written whole (its padding as zero)
            // before the length is set; `index` is a record, with a root and colour.
            unsafe {
                let region = out.add(kept).cast::<u8>();
                let record = _mm256_load_si256(sums.as_ptr().add(index).cast());
                // The box flipped back; the root ends the chain.
                _mm256_storeu_si256(region.cast(), _mm256_xor_si256(record, flip));
                let root_and_color = *roots.get_unchecked(index) as u64 | (*colors.get_unchecked(index) as u64) << 32;
                region.add(32).cast::<u64>().write_unaligned(root_and_color);
            }
            kept += 1;
        }
    }
    // SAFETY: every region up to the new length was written above.
    unsafe { regions.set_len(kept) };
}

/// Block by block, prepares the runs and adds them; returns the count of regions.
///
/// # Safety
/// The features of [`vectors_available`] must be present; the buffers need the sizes
/// [`extract_with_vectors`] gives them.
#[target_feature(enable = "avx2,popcnt,avx512f,avx512bw")]
unsafe fn add_all_runs(runs: &mut [Run], region_of_run: &mut [u32], scratch: &mut SumsScratch) -> usize {
    let mut region_count = 0;
    // Two fresh records: all zero but the first run (words 5 and 13), none.
    let fresh = _mm512_maskz_set1_epi32(0x2020, NO_RUN as i32);
    for block_start in (0..runs.len()).step_by(BLOCK) {
        let block = block_start..(block_start + BLOCK).min(runs.len());
        // SAFETY: as this function's.
        unsafe {
            let block_runs = &runs[block.clone()];
            region_count = prepare_block(block_runs, block_start, fresh, region_of_run, scratch, region_count);
            add_runs(runs, block, region_of_run, scratch);
        }
    }
    region_count
}

/// Points each run of `block` at its root, gives it its parent's region, adds its record
/// (`scratch.block`, from the block's start) to the region's, and chains it before the region's
/// first run (a root, and a background run, before none). Regions are held per run as their
/// records' byte offsets.
///
/// # Safety
/// AVX2 must be present; `block` must be within `runs`, whose parents come at or before their runs,
/// and [`prepare_block`] must have prepared it.
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn add_runs(
    runs: &mut [Run],
    block: std::ops::Range<usize>,
    region_of_run: &mut [u32],
    scratch: &mut SumsScratch,
) {
    let sums = records(&mut scratch.sums).as_mut_ptr().cast::<u8>();
    let block_start = block.start;
    for index in block {
        // SAFETY: `index` is a run, and its parent has been visited (or is itself, a root whose
        // region was set by `prepare_block`): its parent is its root and its region's record
        // offset is known. The records are 32-byte aligned; record and run offsets are within
        // their buffers.
        unsafe {
            let parent = runs.get_unchecked(index).parent as usize;
            runs.get_unchecked_mut(index).parent = runs.get_unchecked(parent).parent;
            let record_offset = *region_of_run.get_unchecked(parent);
            *region_of_run.get_unchecked_mut(index) = record_offset;
            let record = sums.add(record_offset as usize).cast::<RegionSums>();
            let before = _mm256_load_si256(record.cast());
            let run_before = (*record).first_run;
            let run_sums =
                _mm256_load_si256(scratch.block.as_ptr().cast::<RegionSums>().add(index - block_start).cast());
            let added = _mm256_add_epi64(before, run_sums);
            let widest = _mm256_max_epu16(before, run_sums);
            let after = _mm256_blend_epi32::<0b1100_0000>(_mm256_blend_epi32::<0b0010_0000>(added, run_sums), widest);
            _mm256_store_si256(record.cast(), after);
            // Chained before the run before it in its region (a root before none, as is a
            // background run, whose shared record keeps none).
            runs.get_unchecked_mut(index).next = run_before;
        }
    }
}

/// Prepares the runs of `runs` (a block of at most [`BLOCK`], the first numbered `first_index`),
/// sixteen at a time: writes each run's record to the front of `scratch.block` (the last sixteen
/// may be partly garbage), gives each coloured root the next region (from `region_count`, which is
/// returned advanced) with a fresh record (`fresh` holds two), its root and colour, and each
/// background root the shared background record.
///
/// A run's record is eight 32-bit words. The runs' fields are spread over sixteen vector lanes with
/// lane `4l + k` holding run `4k + l`, so that after the two unpacking steps of a transposition the
/// four runs `4k..4k + 4` fall in one vector pair.
///
/// # Safety
/// The features of [`vectors_available`] must be present; the buffers need the sizes
/// [`extract_with_vectors`] gives them.
#[target_feature(enable = "avx2,popcnt,avx512f,avx512bw")]
#[inline]
unsafe fn prepare_block(
    runs: &[Run],
    first_index: usize,
    fresh: __m512i,
    region_of_run: &mut [u32],
    scratch: &mut SumsScratch,
    mut region_count: usize,
) -> usize {
    const { assert!(size_of::<Run>() == 16 && size_of::<RegionSums>() == 32) };
    assert!(runs.len() <= BLOCK && 2 * scratch.block.len() >= BLOCK);
    // Regions number at most the coloured roots before the block.
    assert!(first_index + runs.len() <= region_of_run.len() && region_count <= first_index);
    assert!(
        scratch.roots.len().min(scratch.colors.len()).min(records(&mut scratch.sums).len() - 1)
            >= first_index + runs.len() + FRESH_SLACK
    );
    let background = records(&mut scratch.sums).len() - 1;
    let low_halves = _mm512_set1_epi32(0xffff);
    let zero = _mm512_setzero_si512();
    let in_run_order = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    let run_of_lane = _mm512_setr_epi32(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
    for (group, group_runs) in runs.chunks(16).enumerate() {
        let group_start = first_index + 16 * group;
        // Four runs a load: each run's x, y, width, colour and parent (not its padding byte or its
        // link); runs past the end read as zero.
        let loaded: [__m512i; 4] = std::array::from_fn(|quarter| {
            let present = group_runs.len().saturating_sub(4 * quarter).min(4);
            let bytes = if present == 4 { u64::MAX } else { (1u64 << (16 * present)) - 1 };
            // SAFETY: the mask selects bytes of the runs present only.
            unsafe {
                _mm512_maskz_loadu_epi8(
                    0x0f7f_0f7f_0f7f_0f7f & bytes,
                    group_runs.as_ptr().wrapping_add(4 * quarter).cast(),
                )
            }
        });
        let present: __mmask16 = if group_runs.len() == 16 { u16::MAX } else { (1u16 << group_runs.len()) - 1 };

        // Roots, in run order: the parents (third words) and colours (in the second words).
        let thirds_and_seconds = _mm512_setr_epi32(2, 6, 10, 14, 18, 22, 26, 30, 1, 5, 9, 13, 17, 21, 25, 29);
        let early = _mm512_permutex2var_epi32(loaded[0], thirds_and_seconds, loaded[1]);
        let late = _mm512_permutex2var_epi32(loaded[2], thirds_and_seconds, loaded[3]);
        let (low_eight, high_eight) = (
            _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23),
            _mm512_setr_epi32(8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31),
        );
        let parents = _mm512_permutex2var_epi32(early, low_eight, late);
        let colors = _mm512_srli_epi32::<16>(_mm512_permutex2var_epi32(early, high_eight, late));
        let indices = _mm512_add_epi32(in_run_order, _mm512_set1_epi32(group_start as i32));
        // The adding loop reads each run's parent unchecked: it must have been visited.
        assert!(_mm512_mask_cmpgt_epu32_mask(present, parents, indices) == 0, "a run's parent comes after it");
        let roots = _mm512_mask_cmpeq_epi32_mask(present, parents, indices);
        let colored = _mm512_test_epi32_mask(colors, colors);
        assert!(present & !colored & !roots == 0, "a background run has a parent other than itself");
        let new_regions = roots & colored;
        let regions = _mm512_add_epi32(
            _mm512_maskz_expand_epi32(new_regions, in_run_order),
            _mm512_set1_epi32(region_count as i32),
        );
        let regions = _mm512_mask_blend_epi32(new_regions, _mm512_set1_epi32(background as i32), regions);
        // SAFETY: the group's runs are within `region_of_run`, and the regions, roots and colours
        // have `FRESH_SLACK` entries past the last region.
        unsafe {
            let record_offsets = _mm512_slli_epi32::<5>(regions);
            _mm512_mask_storeu_epi32(region_of_run.as_mut_ptr().add(group_start).cast(), roots, record_offsets);
            // Compressed in registers and stored whole (past the new regions, into the slack):
            // a compressing store to memory is much slower.
            let (roots_out, colors_out) =
                (scratch.roots.as_mut_ptr().add(region_count), scratch.colors.as_mut_ptr().add(region_count));
            _mm512_storeu_si512(roots_out.cast(), _mm512_maskz_compress_epi32(new_regions, indices));
            _mm512_storeu_si512(colors_out.cast(), _mm512_maskz_compress_epi32(new_regions, colors));
            // Fresh records: one, then two a store from the next pair's start, so that no store
            // splits a cache line (the records' pairs are aligned to lines).
            let records = records(&mut scratch.sums).as_mut_ptr();
            _mm256_store_si256(records.add(region_count).cast(), _mm512_castsi512_si256(fresh));
            let fresh_pairs = records.add(region_count.next_multiple_of(2)).cast::<__m512i>();
            for pair in 0..LANES / 2 {
                _mm512_store_si512(fresh_pairs.add(pair), fresh);
            }
        }
        region_count += new_regions.count_ones() as usize;

        // Records: first words (x and y) of runs 4k + l for k < 2 in lanes 2l + k, second words
        // (width and colour) eight lanes on; then the same for k >= 2; then both into lane order.
        let by_pairs = _mm512_setr_epi32(0, 16, 4, 20, 8, 24, 12, 28, 1, 17, 5, 21, 9, 25, 13, 29);
        let early = _mm512_permutex2var_epi32(loaded[0], by_pairs, loaded[1]);
        let late = _mm512_permutex2var_epi32(loaded[2], by_pairs, loaded[3]);
        let first_words = _mm512_setr_epi32(0, 1, 16, 17, 2, 3, 18, 19, 4, 5, 20, 21, 6, 7, 22, 23);
        let second_words = _mm512_add_epi32(first_words, _mm512_set1_epi32(8));
        let x_and_y = _mm512_permutex2var_epi32(early, first_words, late);
        let sizes = _mm512_permutex2var_epi32(early, second_words, late);
        let widths = _mm512_and_si512(sizes, low_halves);
        let x = _mm512_and_si512(x_and_y, low_halves);
        let y = _mm512_srli_epi32::<16>(x_and_y);
        let x2 = _mm512_sub_epi32(_mm512_add_epi32(x, widths), _mm512_set1_epi32(1));
        // A run's column indices sum to width * (x + x2) / 2, its row indices to width * y; both fit
        // 32 bits for runs within a frame.
        let sum_x = _mm512_srli_epi32::<1>(_mm512_mullo_epi32(widths, _mm512_add_epi32(x, x2)));
        let sum_y = _mm512_mullo_epi32(widths, y);
        // Each run becomes its region's first, but a background run names none, so that the
        // background record keeps none.
        let first = _mm512_add_epi32(run_of_lane, _mm512_set1_epi32(group_start as i32));
        let background_lanes = _mm512_testn_epi32_mask(sizes, _mm512_set1_epi32(0xff_0000));
        let first = _mm512_mask_mov_epi32(first, background_lanes, _mm512_set1_epi32(NO_RUN as i32));
        let column_box = _mm512_or_si512(_mm512_xor_si512(x, low_halves), _mm512_slli_epi32::<16>(x2));
        let row_box = _mm512_or_si512(y, _mm512_slli_epi32::<16>(_mm512_xor_si512(y, low_halves)));
        // Words 0-1, 2-3, 4-5 and 6-7 of the records of lanes 4l, 4l + 1 (`.0`) and 4l + 2, 4l + 3 (`.1`).
        let unpack = |a: __m512i, b: __m512i| (_mm512_unpacklo_epi32(a, b), _mm512_unpackhi_epi32(a, b));
        let (sums_x, sums_y, area_first, boxes) =
            (unpack(sum_x, zero), unpack(sum_y, zero), unpack(widths, first), unpack(column_box, row_box));
        // The first and second halves of the records of lanes 4l + k, k = 0..4.
        let halves = [
            (_mm512_unpacklo_epi64(sums_x.0, sums_y.0), _mm512_unpacklo_epi64(area_first.0, boxes.0)),
            (_mm512_unpackhi_epi64(sums_x.0, sums_y.0), _mm512_unpackhi_epi64(area_first.0, boxes.0)),
            (_mm512_unpacklo_epi64(sums_x.1, sums_y.1), _mm512_unpacklo_epi64(area_first.1, boxes.1)),
            (_mm512_unpackhi_epi64(sums_x.1, sums_y.1), _mm512_unpackhi_epi64(area_first.1, boxes.1)),
        ];
        let (lanes_0_1, lanes_2_3) =
            (_mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11), _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15));
        for (k, (first, second)) in halves.into_iter().enumerate() {
            // SAFETY: records `16 * group + 4 * k` to `+ 4` are within the block's `BLOCK`.
            unsafe {
                let out = scratch.block.as_mut_ptr().cast::<RegionSums>().add(16 * group + 4 * k).cast::<__m512i>();
                _mm512_storeu_si512(out, _mm512_permutex2var_epi64(first, lanes_0_1, second));
                _mm512_storeu_si512(out.add(1), _mm512_permutex2var_epi64(first, lanes_2_3, second));
            }
        }
    }
    region_count
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::connect::encode_and_join;
    use crate::region::extract_regions_portably;
    use crate::{RowRunMaps, encode_and_connect};

    /// Runs of pseudo-random colour maps: noisy, of one to many blocks and groups, as left by the
    /// union-find (trees) and after the root pass.
    fn run_sets() -> Vec<Vec<Run>> {
        let mut next_byte = crate::test_bytes::byte_source(0x9e37_79b9_7f4a_7c15);
        let mut sets = Vec::new();
        // Colours past the first sixteen too, whose least areas the listing gathers.
        let maps = [
            (150, 40, &[1, 1, 1, 2, 0, 3][..]),
            (7, 3, &[0, 4][..]),
            (300, 9, &[2, 5][..]),
            (90, 30, &[2, 17, 200][..]),
        ];
        for (width, height, palette) in maps {
            let color_map: Vec<u8> =
                (0..width * height).map(|_| palette[next_byte() as usize % palette.len()]).collect();
            let mut maps = RowRunMaps::default();
            for flatten in [false, true] {
                let mut runs = Vec::new();
                let count = if flatten {
                    encode_and_connect(&color_map, width, height, &mut runs, &mut maps)
                } else {
                    encode_and_join(&color_map, width, height, &mut runs, &mut maps)
                };
                runs.truncate(count);
                sets.push(runs);
            }
        }
        sets
    }

    /// Asserts that `region`'s chain goes from its last run in row order up to its root, which
    /// ends it, and covers its area.
    fn assert_chained_backwards(region: &Region, runs: &[Run]) {
        let (mut index, mut area) = (region.first_run, 0);
        loop {
            let run = runs[index as usize];
            assert_eq!(run.parent, region.last_run, "run {index} is not in its region");
            area += run.width as u32;
            if run.next == NO_RUN {
                break;
            }
            assert!(run.next < index, "run {index} is chained to a later run");
            index = run.next;
        }
        assert_eq!((index, area), (region.last_run, region.area));
    }

    #[test]
    fn the_vector_extraction_matches_the_portable_one() {
        if !vectors_available() {
            eprintln!("skipped: this processor has no AVX-512");
            return;
        }
        let (mut region_of_run, mut scratch) = (Vec::new(), SumsScratch::default());
        for runs in run_sets() {
            let (mut portable_runs, mut portable) = (runs.clone(), Vec::new());
            extract_regions_portably(&mut portable_runs, &mut region_of_run, &mut portable);
            assert!(portable.len() > 1);
            let (mut vector_runs, mut vector) = (runs.clone(), Vec::new());
            // Twice over the same runs: the second pass starts from the first's roots and chains.
            for _ in 0..2 {
                extract_with_vectors(&mut vector_runs, &mut region_of_run, &mut scratch, &[0; 256], &mut vector);
                assert_eq!(vector, portable, "{} runs", runs.len());
                assert_eq!(vector_runs, portable_runs, "{} runs", runs.len());
            }
            for region in &vector {
                assert_chained_backwards(region, &vector_runs);
            }
            // Least areas keep the larger regions, in order.
            let mut min_areas = [3; 256];
            (min_areas[2], min_areas[17], min_areas[200]) = (5, 2, 6);
            let (mut vector_runs, mut vector) = (runs.clone(), Vec::new());
            extract_with_vectors(&mut vector_runs, &mut region_of_run, &mut scratch, &min_areas, &mut vector);
            portable.retain(|region| region.area >= min_areas[region.color as usize]);
            assert!(!portable.is_empty());
            assert_eq!(vector, portable, "{} runs, least areas", runs.len());
        }
        // No runs, no regions (the last frame's are cleared).
        let mut regions = vec![Region::from_run(&Run { width: 1, color: 1, ..Run::default() }, 0)];
        extract_with_vectors(&mut [], &mut region_of_run, &mut scratch, &[0; 256], &mut regions);
        assert!(regions.is_empty());
    }
}
