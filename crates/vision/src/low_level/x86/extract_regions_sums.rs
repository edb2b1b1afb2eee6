//! Region extraction with AVX-512, in two steps per block of runs. First, sixteen runs at a time,
//! as vectors: the runs are checked, each run's statistics are laid out as a region record at the
//! run's own index, and each coloured root starts a region whose record is its own. Then, run by
//! run in order, each run that is not a root takes its parent's root (known by then: the parent
//! comes before it), adds its record to the root's with one load, three vector operations (four
//! once run indices pass 16 bits) and one store, and is chained before the root's first run. A
//! vector gather of the parents' roots, sixteen at once, took longer than these scalar loads.
//! Last, sixteen regions at a time, those of at least their colour's least area are listed.

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

use crate::low_level::region::{MinAreas, Region};
use crate::low_level::runs::Run;
use crate::low_level::x86::tokens::Avx512Token;

/// Runs whose records are made before they are added, one bit each in a 64-bit mask of the runs
/// to add.
const BLOCK: usize = 64;

/// Runs a vector step takes.
const LANES: usize = 16;

/// The most runs the vector extraction takes: a region's root run and its colour share 32 bits
/// (24 and 8), and the listing gathers each region's area by a signed 32-bit word index, eight
/// words a record. A frame of 1920x1080 has at most 2^21 runs.
pub(crate) const MAX_VECTOR_RUNS: usize = 1 << ROOT_BITS;

/// The bits of a region's root run in its root and colour.
const ROOT_BITS: u32 = 24;

/// The root run's bits of a root and colour.
const ROOT_MASK: u32 = (1 << ROOT_BITS) - 1;

/// A region's statistics while its runs are added (or one run's, to be added), laid out for the
/// vector operations: the sums and the area are added (the area as the low half of a 64-bit lane
/// whose high half, the first run of the region's chain, is replaced by the run added, or kept by
/// the 16-bit maximum with it where run indices fit 16 bits), and the box's 16-bit fields are kept
/// by an unsigned maximum, the left column and the top row flipped so that their minimums become
/// maximums. The bottom row is a maximum because runs arrive in row order. A root's record starts
/// as its own run's, whose first run is the root: the root ends the chain. The chain is built
/// backwards so that each run's link is stored in its own slot, not its predecessor's.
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
    /// In pairs: the record of each run (a root's is its region's), then [`LANES`] more.
    sums: Vec<RecordPair>,
    /// The root run of each region in the low [`ROOT_BITS`] and its colour above, then [`LANES`]
    /// more: one list, so that the new regions of a group are listed by one compress.
    roots_and_colors: Vec<u32>,
}

/// The box's 64 bits of a record (left column, right column, bottom row, top row, 16 bits each)
/// with the fields stored flipped set: the left column and the top row.
const FLIPPED_BOX_FIELDS: u64 = 0xffff_0000_0000_ffff;

/// Two records, aligned to a cache line, so that vector stores of two records never split one.
#[repr(C, align(64))]
#[derive(Debug, Clone, Copy, Default)]
struct RecordPair([RegionSums; 2]);

/// The records of `pairs`, in order.
fn records(pairs: &mut [RecordPair]) -> &mut [RegionSums] {
    // SAFETY: a pair is two records and nothing else (`repr(C)`, 64 bytes).
    unsafe { std::slice::from_raw_parts_mut(pairs.as_mut_ptr().cast(), 2 * pairs.len()) }
}

/// As [`crate::extract_regions_of_least_area`] for runs whose roots' links are none (as every
/// run's is when encoded, and every root's after an extraction), with AVX-512. The roots' links
/// are not written: each root ends its region's chain as it is.
pub(crate) fn extract_with_vectors(
    token: Avx512Token,
    runs: &mut [Run],
    scratch: &mut SumsScratch,
    min_areas: &MinAreas,
    regions: &mut Vec<Region>,
) {
    let _ = token;
    assert!(runs.len() <= MAX_VECTOR_RUNS, "too many runs for the vector extraction");
    regions.clear();
    let run_count = runs.len();
    if run_count == 0 {
        return;
    }
    // Each group of sixteen writes whole: its records, and its new regions' roots and colours from
    // the count so far. The buffers only grow: in a stream of frames, each grown again after a
    // frame of fewer runs was filled again (up to 64 KiB between the real frames).
    let (pairs, entries) = ((run_count + LANES).div_ceil(2), run_count + LANES);
    if scratch.sums.len() < pairs {
        scratch.sums.resize(pairs, RecordPair::default());
    }
    if scratch.roots_and_colors.len() < entries {
        scratch.roots_and_colors.resize(entries, 0);
    }
    // SAFETY: the token proves the features, and the buffers have the sizes needed.
    let region_count = unsafe { add_all_runs(runs, scratch) };
    // SAFETY: as above; the roots and colours have an entry per region.
    unsafe {
        let roots_and_colors = &mut scratch.roots_and_colors[..region_count + LANES];
        list_regions(records(&mut scratch.sums), roots_and_colors, region_count, min_areas, regions);
    }
}

/// Replaces `regions` with a region per entry of the first `region_count` of `roots_and_colors`
/// (a root run in the low [`ROOT_BITS`], its colour above) whose record (at the root's index) has
/// at least its colour's least area: a record is the first 32 bytes of its region with the left
/// column and top row flipped back. Sixteen regions at a time, their areas and their colours'
/// least areas are gathered and compared, and the kept entries compressed to the front of
/// `roots_and_colors` (over entries already read); then only the kept regions are written (on a
/// noisy frame, one in fifteen), in one loop. Written group by group instead, each group's test
/// for a kept region and the loop over its few mispredicted.
///
/// # Safety
/// AVX2 and AVX-512 F must be present; every root must index a record of `sums`;
/// `roots_and_colors` must have [`LANES`] entries past the regions'.
#[target_feature(enable = "avx2,avx512f,popcnt")]
unsafe fn list_regions(
    sums: &[RegionSums],
    roots_and_colors: &mut [u32],
    region_count: usize,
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
    assert!(region_count + LANES <= roots_and_colors.len());
    // SAFETY: the table has 256 entries.
    let first_least = unsafe { _mm512_loadu_si512(min_areas.as_ptr().cast()) };
    let mut kept = 0;
    for first in (0..region_count).step_by(LANES) {
        let present = (region_count - first).min(LANES);
        let valid: __mmask16 = if present == LANES { u16::MAX } else { (1 << present) - 1 };
        // SAFETY: the valid lanes are regions `first..first + present`; each root has a record,
        // whose area is word `8 * root + 4` of the records; colours are bytes, so their least
        // areas are within the table. The kept entries are stored from `kept`, at most `first`,
        // so over entries already loaded and the slack.
        unsafe {
            let zero = _mm512_setzero_si512();
            let entries = _mm512_maskz_loadu_epi32(valid, roots_and_colors.as_ptr().add(first).cast());
            let root_lanes = _mm512_and_si512(entries, _mm512_set1_epi32(ROOT_MASK as i32));
            let area_words = _mm512_add_epi32(_mm512_slli_epi32::<3>(root_lanes), _mm512_set1_epi32(4));
            let areas = _mm512_mask_i32gather_epi32::<4>(zero, valid, area_words, sums.as_ptr().cast());
            let colors = _mm512_srli_epi32::<ROOT_BITS>(entries);
            // The first sixteen colours' least areas from a register; others gathered.
            let least = if _mm512_mask_cmpge_epu32_mask(valid, colors, _mm512_set1_epi32(16)) == 0 {
                _mm512_permutexvar_epi32(colors, first_least)
            } else {
                _mm512_mask_i32gather_epi32::<4>(zero, valid, colors, min_areas.as_ptr().cast())
            };
            let keep = _mm512_mask_cmpge_epu32_mask(valid, areas, least);
            let kept_entries = _mm512_maskz_compress_epi32(keep, entries);
            _mm512_storeu_si512(roots_and_colors.as_mut_ptr().add(kept).cast(), kept_entries);
            kept += keep.count_ones() as usize;
        }
    }
    regions.clear();
    regions.reserve(kept);
    let flip = _mm256_setr_epi64x(0, 0, 0, FLIPPED_BOX_FIELDS as i64);
    let out = regions.as_mut_ptr();
    for (index, &entry) in roots_and_colors[..kept].iter().enumerate() {
        // SAFETY: the records are 32-byte aligned; `regions` has room for the kept regions, and
        // each one's 40 bytes are written whole (its padding as zero) before the length is set;
        // each entry is a region, whose root has a record.
        unsafe {
            let region = out.add(index).cast::<u8>();
            let root = entry & ROOT_MASK;
            let record = _mm256_load_si256(sums.as_ptr().add(root as usize).cast());
            // The box flipped back; the root ends the chain.
            _mm256_storeu_si256(region.cast(), _mm256_xor_si256(record, flip));
            let root_and_color = root as u64 | ((entry >> ROOT_BITS) as u64) << 32;
            region.add(32).cast::<u64>().write_unaligned(root_and_color);
        }
    }
    // SAFETY: every region up to the new length was written above.
    unsafe { regions.set_len(kept) };
}

/// Block by block, prepares the runs and adds those that are not roots; returns the count of
/// regions. Where every run index fits 16 bits, the adding takes a record's first run by the
/// 16-bit maximum that keeps its box (a later run's index is larger), one instruction fewer.
///
/// # Safety
/// The features of the AVX-512 level must be present; the buffers need the sizes
/// [`extract_with_vectors`] gives them.
#[target_feature(enable = "avx2,bmi1,popcnt,avx512f,avx512bw")]
unsafe fn add_all_runs(runs: &mut [Run], scratch: &mut SumsScratch) -> usize {
    let sixteen_bit_runs = runs.len() <= 1 << 16;
    let mut region_count = 0;
    for block_start in (0..runs.len()).step_by(BLOCK) {
        let block = block_start..(block_start + BLOCK).min(runs.len());
        // SAFETY: as this function's.
        let prepared = unsafe { prepare_block(&runs[block.clone()], block_start, scratch, region_count) };
        region_count = prepared.region_count;
        let sums = records(&mut scratch.sums).as_mut_ptr();
        // Both run pointers from one, so that neither invalidates the other.
        let all_runs = runs.as_mut_ptr();
        // SAFETY: the block's runs and records are within their buffers.
        let adding = unsafe {
            BlockAdding { all_runs, runs: all_runs.add(block_start), run_records: sums.add(block_start), records: sums }
        };
        // SAFETY: the block was prepared just above, and the runs before it added.
        unsafe {
            if sixteen_bit_runs {
                adding.add_runs::<true>(prepared.to_add);
            } else {
                adding.add_runs::<false>(prepared.to_add);
            }
        }
    }
    region_count
}

/// Where the adding of one block's runs reads and writes.
struct BlockAdding {
    /// All the runs: those before the block's already point at their roots, as do the block's
    /// once added, and roots at themselves.
    all_runs: *mut Run,
    /// The block's runs.
    runs: *mut Run,
    /// The records of the block's runs.
    run_records: *mut RegionSums,
    /// The records of all runs (a root's is its region's).
    records: *mut RegionSums,
}

impl BlockAdding {
    /// Adds the block's runs of `to_add` (bit `i` for run `i`) in order.
    ///
    /// # Safety
    /// As [`BlockAdding::add_run`]'s, for each run of `to_add`.
    #[inline(always)]
    unsafe fn add_runs<const SIXTEEN_BIT_RUNS: bool>(&self, mut to_add: u64) {
        while to_add != 0 {
            let offset = to_add.trailing_zeros() as usize;
            to_add &= to_add - 1;
            // SAFETY: as this function's.
            unsafe { self.add_run::<SIXTEEN_BIT_RUNS>(offset) };
        }
    }

    /// Points the block's run `offset` at its parent's root, adds its record to the root's (its
    /// region's), and chains it before the region's first run.
    ///
    /// # Safety
    /// AVX2 must be present; the pointers must be [`add_all_runs`]'s for a block that
    /// [`prepare_block`] prepared, `offset` a run of it that is not a root, and the earlier runs of
    /// its region must have been added; with `SIXTEEN_BIT_RUNS`, every run index fits 16 bits.
    #[inline(always)]
    unsafe fn add_run<const SIXTEEN_BIT_RUNS: bool>(&self, offset: usize) {
        // The run's offset times four, from which its record (32 bytes: eight times that) and its
        // run (16 bytes: four times) are addressed by scaled addressing.
        let scaled_offset = opaque(offset * 4);
        const { assert!(size_of::<RegionSums>() == 32 && size_of::<Run>() == 16) };
        // SAFETY: the run, its parent (which comes before it: `prepare_block` checked), the
        // parent's root (a run: the parent's own parent, set when it was added) and their records
        // are within their buffers; the records are 32-byte aligned.
        unsafe {
            let run = &mut *self.runs.byte_add(4 * scaled_offset);
            // The parent comes before the run, so it points at its root already: it is in an
            // earlier block, or was added before this run, or is a root.
            let root = (*self.all_runs.add(run.parent as usize)).parent;
            // The root's record: 32 bytes an index, as eight (hidden) times four.
            let record = self.records.byte_add(4 * opaque(root as usize * 8));
            let before = _mm256_load_si256(record.cast());
            let run_before = (*record).first_run;
            let run_sums = _mm256_load_si256(self.run_records.byte_add(8 * scaled_offset).cast());
            let added = _mm256_add_epi64(before, run_sums);
            let widest = _mm256_max_epu16(before, run_sums);
            // Sums and area added, box widened, and the first run replaced by the run's own.
            let after = if SIXTEEN_BIT_RUNS {
                _mm256_blend_epi32::<0b1110_0000>(added, widest)
            } else {
                _mm256_blend_epi32::<0b1100_0000>(_mm256_blend_epi32::<0b0010_0000>(added, run_sums), widest)
            };
            _mm256_store_si256(record.cast(), after);
            run.parent = root;
            // Chained before the run of its region before it (the region's second run before the
            // root).
            run.next = run_before;
        }
    }
}

/// `value`, hidden from the compiler's arithmetic by an empty instruction that takes and returns
/// it in a register. The adding loop's offsets go through this so that they address by scaled
/// addressing: seen through, each use gets its own shift, and the loop that bounds the extraction
/// three instructions more.
#[inline(always)]
fn opaque(mut value: usize) -> usize {
    // SAFETY: the instruction is empty: it reads and writes nothing but the register.
    unsafe { std::arch::asm!("/* {0} */", inout(reg) value, options(pure, nomem, nostack, preserves_flags)) };
    value
}

/// What [`prepare_block`] leaves for the adding.
struct PreparedBlock {
    /// The count of regions after the block's.
    region_count: usize,
    /// Bit `i` set where the block's run `i` is to be added (is not a root).
    to_add: u64,
}

/// Prepares the runs of `runs` (a block of at most [`BLOCK`], the first numbered `first_index`),
/// sixteen at a time. Writes each run's record at its index in `scratch.sums`, and
/// gives each coloured root the next region (from `region_count`), listing its root and colour.
///
/// The records are made in 64-bit lanes, eight runs a vector in the order 0, 4, 1, 5, 2, 6, 3, 7,
/// which the two steps of their transposition put back in run order.
///
/// # Safety
/// The features of the AVX-512 level must be present; the buffers need the sizes
/// [`extract_with_vectors`] gives them.
#[target_feature(enable = "avx2,popcnt,avx512f,avx512bw")]
#[inline]
unsafe fn prepare_block(
    runs: &[Run],
    first_index: usize,
    scratch: &mut SumsScratch,
    mut region_count: usize,
) -> PreparedBlock {
    const { assert!(size_of::<Run>() == 16 && size_of::<RegionSums>() == 32) };
    assert!(runs.len() <= BLOCK);
    // Regions number at most the coloured roots before the block.
    assert!(region_count <= first_index);
    let end = first_index + runs.len().next_multiple_of(LANES);
    assert!(scratch.roots_and_colors.len().min(records(&mut scratch.sums).len()) >= end);
    let in_run_order = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    let mut to_add = 0;
    for (group, group_runs) in runs.chunks(LANES).enumerate() {
        let group_start = first_index + LANES * group;
        // Four runs a load: each run's x, y, width, colour and parent (not its padding byte or its
        // link); runs past the end read as zero.
        const FIELDS: u64 = 0x0f7f_0f7f_0f7f_0f7f;
        // Whole groups (all but a frame's last) load with one constant mask.
        let masks: [u64; 4] = if group_runs.len() == LANES {
            [FIELDS; 4]
        } else {
            std::array::from_fn(|quarter| {
                let present = group_runs.len().saturating_sub(4 * quarter).min(4);
                FIELDS & if present == 4 { u64::MAX } else { (1u64 << (16 * present)) - 1 }
            })
        };
        let loaded: [__m512i; 4] = std::array::from_fn(|quarter| {
            // SAFETY: the mask selects bytes of the runs present only.
            unsafe { _mm512_maskz_loadu_epi8(masks[quarter], group_runs.as_ptr().wrapping_add(4 * quarter).cast()) }
        });
        let present: __mmask16 = if group_runs.len() == LANES { u16::MAX } else { (1u16 << group_runs.len()) - 1 };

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
        let group_first = _mm512_set1_epi32(group_start as i32);
        let indices = _mm512_add_epi32(in_run_order, group_first);
        // The adding loop reads each parent's parent unchecked: every parent must come at or
        // before its run.
        assert!(_mm512_mask_cmpgt_epu32_mask(present, parents, indices) == 0, "a run's parent comes after it");
        let roots = _mm512_mask_cmpeq_epi32_mask(present, parents, indices);
        let colored = _mm512_test_epi32_mask(colors, colors);
        assert!(present & !colored & !roots == 0, "a background run has a parent other than itself");
        to_add |= ((present & !roots) as u64) << (LANES * group);

        // The new regions' roots and colours, compressed in registers and stored whole (past the
        // new regions, into the slack): a compressing store to memory is much slower. Colours
        // are bytes, and run indices fit below them (`MAX_VECTOR_RUNS`).
        let new_regions = roots & colored;
        let roots_and_colors = _mm512_or_si512(indices, _mm512_slli_epi32::<ROOT_BITS>(colors));
        // SAFETY: the list has sixteen entries from `region_count`, which is at most the group's
        // start (checked above).
        unsafe {
            let out = scratch.roots_and_colors.as_mut_ptr().add(region_count);
            _mm512_storeu_si512(out.cast(), _mm512_maskz_compress_epi32(new_regions, roots_and_colors));
        }
        region_count += new_regions.count_ones() as usize;

        // Records, eight runs at a time.
        let lanes_high = _mm512_setr_epi64(0, 4 << 32, 1 << 32, 5 << 32, 2 << 32, 6 << 32, 3 << 32, 7 << 32);
        let (runs_0_1, runs_2_3) =
            (_mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11), _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15));
        for half in 0..2 {
            // Each run's fields by a byte shuffle within its 128-bit lane, two fields a shuffle,
            // and the runs of two loads interleaved by an unpack: x and the width, then y and the
            // box's fields laid out as [x, 0, y, y] in 16-bit slots. Taken apart by masks and
            // shifts of whole 64-bit halves, the fields took nine more operations.
            let (first_four, last_four) = (loaded[2 * half], loaded[2 * half + 1]);
            let x_and_width =
                _mm512_broadcast_i32x4(_mm_setr_epi8(0, 1, -1, -1, -1, -1, -1, -1, 4, 5, -1, -1, -1, -1, -1, -1));
            let y_and_box =
                _mm512_broadcast_i32x4(_mm_setr_epi8(2, 3, -1, -1, -1, -1, -1, -1, 0, 1, -1, -1, 2, 3, 2, 3));
            let (early, late) =
                (_mm512_shuffle_epi8(first_four, x_and_width), _mm512_shuffle_epi8(last_four, x_and_width));
            let (x, width) = (_mm512_unpacklo_epi64(early, late), _mm512_unpackhi_epi64(early, late));
            let (early, late) = (_mm512_shuffle_epi8(first_four, y_and_box), _mm512_shuffle_epi8(last_four, y_and_box));
            let (y, box_layout) = (_mm512_unpacklo_epi64(early, late), _mm512_unpackhi_epi64(early, late));
            // A run's column indices sum to width * (x + x2) / 2, its row indices to width * y.
            let x2 = _mm512_sub_epi64(_mm512_add_epi64(x, width), _mm512_set1_epi64(1));
            let sum_x = _mm512_srli_epi64::<1>(_mm512_mul_epu32(width, _mm512_add_epi64(x2, x)));
            let sum_y = _mm512_mul_epu32(width, y);
            let own_index = _mm512_add_epi64(lanes_high, _mm512_set1_epi64(((group_start + 8 * half) as i64) << 32));
            let area_first = _mm512_or_si512(width, own_index);
            // The left column and top row flipped, the right column put in: (layout ^ flip) | x2 << 16.
            let flip = _mm512_set1_epi64(FLIPPED_BOX_FIELDS as i64);
            let boxes = _mm512_ternarylogic_epi64::<0xbe>(box_layout, flip, _mm512_slli_epi64::<16>(x2));
            // Each 128-bit lane k: the sums, and the rest, of run k (`low`) and of run 4 + k (`high`).
            let (sums_low, sums_high) = (_mm512_unpacklo_epi64(sum_x, sum_y), _mm512_unpackhi_epi64(sum_x, sum_y));
            let (rest_low, rest_high) =
                (_mm512_unpacklo_epi64(area_first, boxes), _mm512_unpackhi_epi64(area_first, boxes));
            // SAFETY: the group's sixteen records are within the records (checked above); they
            // start at a multiple of sixteen, so each pair is one aligned cache line.
            unsafe {
                let out = records(&mut scratch.sums).as_mut_ptr().add(group_start + 8 * half).cast::<__m512i>();
                _mm512_store_si512(out, _mm512_permutex2var_epi64(sums_low, runs_0_1, rest_low));
                _mm512_store_si512(out.add(1), _mm512_permutex2var_epi64(sums_low, runs_2_3, rest_low));
                _mm512_store_si512(out.add(2), _mm512_permutex2var_epi64(sums_high, runs_0_1, rest_high));
                _mm512_store_si512(out.add(3), _mm512_permutex2var_epi64(sums_high, runs_2_3, rest_high));
            }
        }
    }
    PreparedBlock { region_count, to_add }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::encode_and_connect::encode_and_join;
    use crate::low_level::encode_and_connect::{RowRunMaps, encode_and_connect};
    use crate::low_level::extract_regions::extract_regions_portably;
    use crate::low_level::runs::NO_RUN;

    /// Runs of pseudo-random colour maps: noisy, of one to many blocks and groups, as left by the
    /// union-find (trees) and after the root pass.
    fn run_sets() -> Vec<Vec<Run>> {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x9e37_79b9_7f4a_7c15);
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
    fn frames_of_more_than_65536_runs_take_the_general_adding() {
        let Some(token) = Avx512Token::detect() else {
            eprintln!("skipped: the avx512 region sums (this processor has no AVX-512)");
            return;
        };
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x6a09_e667_f3bc_c909);
        let (width, height) = (420, 400);
        let color_map: Vec<u8> = (0..width * height).map(|_| [1, 2, 3][next_byte() as usize % 3]).collect();
        let mut runs = Vec::new();
        let count = encode_and_join(&color_map, width, height, &mut runs, &mut RowRunMaps::default());
        runs.truncate(count);
        assert!(count > 1 << 16, "{count} runs");
        let (mut portable_runs, mut portable) = (runs.clone(), Vec::new());
        extract_regions_portably(&mut portable_runs, &mut Default::default(), &[0; 256], &mut portable);
        let (mut vector_runs, mut vector) = (runs, Vec::new());
        let mut scratch = SumsScratch::default();
        extract_with_vectors(token, &mut vector_runs, &mut scratch, &[0; 256], &mut vector);
        assert_eq!(vector, portable);
        assert_eq!(vector_runs, portable_runs);
    }

    #[test]
    fn the_vector_extraction_matches_the_portable_one() {
        let Some(token) = Avx512Token::detect() else {
            eprintln!("skipped: the avx512 region sums (this processor has no AVX-512)");
            return;
        };
        let (mut portable_scratch, mut scratch) = (Default::default(), SumsScratch::default());
        let sets = run_sets();
        // Some trees have a parent among the sixteen runs of its own group, whose root the adding
        // loop knows only once it has added that parent.
        let within_group = |runs: &Vec<Run>| {
            runs.iter()
                .enumerate()
                .any(|(index, run)| run.parent as usize != index && run.parent as usize >= index / 16 * 16)
        };
        assert!(sets.iter().any(within_group));
        for runs in sets {
            let (mut portable_runs, mut portable) = (runs.clone(), Vec::new());
            extract_regions_portably(&mut portable_runs, &mut portable_scratch, &[0; 256], &mut portable);
            assert!(portable.len() > 1);
            let (mut vector_runs, mut vector) = (runs.clone(), Vec::new());
            // Twice over the same runs: the second pass starts from the first's roots and chains.
            for _ in 0..2 {
                extract_with_vectors(token, &mut vector_runs, &mut scratch, &[0; 256], &mut vector);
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
            extract_with_vectors(token, &mut vector_runs, &mut scratch, &min_areas, &mut vector);
            portable.retain(|region| region.area >= min_areas[region.color as usize]);
            assert!(!portable.is_empty());
            assert_eq!(vector, portable, "{} runs, least areas", runs.len());
        }
        // No runs, no regions (the last frame's are cleared).
        let mut regions = vec![Region::from_run(&Run { width: 1, color: 1, ..Run::default() }, 0)];
        extract_with_vectors(token, &mut [], &mut scratch, &[0; 256], &mut regions);
        assert!(regions.is_empty());
    }
}
