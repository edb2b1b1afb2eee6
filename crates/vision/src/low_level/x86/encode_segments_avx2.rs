//! The segment loop eight segments at a time with AVX2, for rows of at most [`MAX_WIDTH`] pixels
//! (the AIBO's 176 and 208). Each segment of a row (listed from its start bits) is a 32-bit lane:
//! its colour (gathered from the row), its width, the same-as-above bits under its first 32 pixels
//! (from the row's mask words, held in a register as 32-bit halves), and from the first of those
//! the run above it, found by counting the row above's segment starts up to that pixel (its start
//! halves and their counts held in registers too), whose parent, kept per segment
//! (`encode_parents_by_rank`), is gathered. No per-pixel map is filled and no branch is taken on a
//! segment's pixels. The kept runs are compressed by a table of lane orders, laid out as [`Run`]s
//! and stored two to a vector. Segments that touch more than one run above, or are longer than 32
//! pixels, are then joined one by one, in order, as the scalar loop joins them, once the row's
//! steps are done (no step reads what a join changes: the joins change only earlier rows' runs).

use std::arch::x86_64::*;

use crate::low_level::row_masks::{LISTING_SLACK, RowMasks, list_set_bits};
use crate::low_level::runs::Run;
use crate::low_level::segment_loop::{RowsOfParents, join_one_by_one};
use crate::low_level::x86::encode_parents_by_rank::SegmentParents;
use crate::low_level::x86::tokens::Avx2Token;

/// The widest row the loop takes: a segment's window, from its start, reads the 32-bit half of
/// the row's mask words that holds the start and the next one, and the row's halves must fit one
/// register with a zero half after them.
pub(crate) const MAX_WIDTH: usize = 7 * 32;

/// Segments a step.
const LANES: usize = 8;

/// Pixels of a segment a step looks at; longer segments are joined one by one.
const WINDOW: i32 = 32;

/// Per-row scratch of the loop, reused from frame to frame.
#[derive(Debug, Clone, Default)]
pub(crate) struct SegmentSteps {
    /// The current row's segment starts, then its width, then room for the listing and a step.
    starts: Vec<u16>,
    /// The current row's pixels and zeros after them, for the colour gathers' 4-byte loads.
    row: Vec<u8>,
    /// The run each segment of the current row was written as, and a step's room more.
    run_indices: Vec<u32>,
    /// The current row's segments to join one by one, and a step's room more.
    pending: Vec<u32>,
}

/// For each set of kept lanes (bit `i` for lane `i`), the kept lanes in order, then the others.
const KEPT_LANES: [[u8; LANES]; 256] = {
    let mut orders = [[0; LANES]; 256];
    let mut kept = 0;
    while kept < 256 {
        let (mut lane, mut next) = (0, 0);
        while lane < LANES {
            if kept >> lane & 1 == 1 {
                orders[kept][next] = lane as u8;
                next += 1;
            }
            lane += 1;
        }
        kept += 1;
    }
    orders
};

/// For each set of kept lanes, the kept lanes before each lane.
const KEPT_BEFORE: [[u8; LANES]; 256] = {
    let mut counts = [[0; LANES]; 256];
    let mut kept = 0;
    while kept < 256 {
        let mut lane = 1;
        while lane < LANES {
            counts[kept][lane] = counts[kept][lane - 1] + (kept >> (lane - 1) & 1) as u8;
            lane += 1;
        }
        kept += 1;
    }
    counts
};

/// Encodes and joins every row of a colour map no wider than [`MAX_WIDTH`], given its `masks`, as
/// the scalar segment loop does; returns the count of runs.
pub(crate) fn encode_rows(
    token: Avx2Token,
    color_map: &[u8],
    width: usize,
    runs: &mut Vec<Run>,
    masks: &RowMasks,
    parents: &mut SegmentParents,
    steps: &mut SegmentSteps,
) -> usize {
    let _ = token;
    // SAFETY: the token proves the features of the AVX2 level, which are the kernel's.
    unsafe { encode_rows_kernel(color_map, width, runs, masks, parents, steps) }
}

/// One row's registers: its same-as-above halves, and the row above's start halves and the
/// segments before each.
struct RowVectors {
    same_as_above: __m256i,
    starts_above: __m256i,
    ranks_above: __m256i,
}

/// [`encode_rows`]'s body.
///
/// # Safety
/// The features of the AVX2 level ([`Avx2Token`]) must be present.
#[target_feature(enable = "avx2,bmi1,bmi2,lzcnt,popcnt")]
unsafe fn encode_rows_kernel(
    color_map: &[u8],
    width: usize,
    runs: &mut Vec<Run>,
    masks: &RowMasks,
    parents: &mut SegmentParents,
    steps: &mut SegmentSteps,
) -> usize {
    assert!(width > 0 && width <= MAX_WIDTH && color_map.len().is_multiple_of(width));
    steps.starts.resize(width + 1 + LISTING_SLACK + LANES, 0);
    steps.row.resize(width + 4, 0);
    steps.run_indices.resize(width + LANES, 0);
    steps.pending.resize(width + LANES, 0);
    let mut count = 0;
    for (y, row) in color_map.chunks_exact(width).enumerate() {
        if runs.len() < count + width + LANES {
            runs.resize((count + width + LANES).max(2 * runs.len()), Run::default());
        }
        let row_starts = masks.starts(y);
        let starts_above = if y > 0 { masks.starts(y - 1) } else { row_starts };
        let same_as_above = masks.same_as_above(y);
        let mut row_parents = parents.row(width, y, row_starts, starts_above);
        let segment_count = list_set_bits(&row_starts[..row_starts.len() - 1], &mut steps.starts);
        steps.starts[segment_count] = width as u16;
        steps.row[..width].copy_from_slice(row);
        let vectors = RowVectors {
            same_as_above: halves(same_as_above),
            starts_above: halves(starts_above),
            ranks_above: ranks_of_halves(starts_above),
        };
        let mut pending = 0;
        for first in (0..segment_count).step_by(LANES) {
            // SAFETY: the features are present (this function's contract); `first` is a segment of
            // the row, and every buffer has a step's room past the row's segments (sized above and
            // by `SegmentParents`); `runs` has room for the row's runs and a step more.
            let (kept, joined) = unsafe {
                let step = Step { first, segment_count, y, count };
                step.encode(&vectors, steps, row_parents.parents_above, row_parents.parents, runs, pending)
            };
            count += kept;
            pending += joined;
        }
        for &segment in &steps.pending[..pending] {
            let segment = segment as usize;
            let (start, end) = (usize::from(steps.starts[segment]), usize::from(steps.starts[segment + 1]));
            let own = steps.run_indices[segment];
            let parent = join_one_by_one(row, same_as_above, &mut row_parents, runs, (start, end), own);
            runs[own as usize].parent = parent;
            row_parents.parents[segment] = parent;
        }
    }
    count
}

/// The first 256 bits of a row's words (zero past them), as eight 32-bit halves.
#[target_feature(enable = "avx2")]
#[inline]
fn halves(words: &[u64]) -> __m256i {
    let mut first = [0u64; 4];
    let length = words.len().min(4);
    first[..length].copy_from_slice(&words[..length]);
    // SAFETY: the load reads the array.
    unsafe { _mm256_loadu_si256(first.as_ptr().cast()) }
}

/// The set bits of a row's words before each of its first eight 32-bit halves.
#[target_feature(enable = "avx2,popcnt")]
#[inline]
fn ranks_of_halves(words: &[u64]) -> __m256i {
    let mut ranks = [0u32; LANES];
    let mut before = 0;
    for (half, rank) in ranks.iter_mut().enumerate() {
        *rank = before;
        let word = words.get(half / 2).copied().unwrap_or(0);
        before += ((word >> (32 * (half % 2))) as u32).count_ones();
    }
    // SAFETY: the load reads the array.
    unsafe { _mm256_loadu_si256(ranks.as_ptr().cast()) }
}

/// The set bits of each 32-bit lane.
#[target_feature(enable = "avx2")]
#[inline]
fn count_ones(lanes: __m256i) -> __m256i {
    {
        let nibbles = _mm256_set1_epi8(0x0f);
        let counts = _mm256_setr_epi8(
            0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4, 0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4,
        );
        let low = _mm256_shuffle_epi8(counts, _mm256_and_si256(lanes, nibbles));
        let high = _mm256_shuffle_epi8(counts, _mm256_and_si256(_mm256_srli_epi16::<4>(lanes), nibbles));
        let pairs = _mm256_maddubs_epi16(_mm256_add_epi8(low, high), _mm256_set1_epi8(1));
        _mm256_madd_epi16(pairs, _mm256_set1_epi16(1))
    }
}

/// The place of each 32-bit lane's lowest set bit (any value in a lane of no set bits).
#[target_feature(enable = "avx2")]
#[inline]
fn lowest_set_bits(lanes: __m256i) -> __m256i {
    {
        // The lowest bit alone is a power of two, which a float holds exactly: its exponent is
        // the place (bit 31, as a negative number, has the same exponent).
        let lowest = _mm256_and_si256(lanes, _mm256_sub_epi32(_mm256_setzero_si256(), lanes));
        let exponents = _mm256_srli_epi32::<23>(_mm256_castps_si256(_mm256_cvtepi32_ps(lowest)));
        _mm256_sub_epi32(_mm256_and_si256(exponents, _mm256_set1_epi32(0xff)), _mm256_set1_epi32(127))
    }
}

/// One step: the row's segments from `first`, up to eight.
struct Step {
    first: usize,
    segment_count: usize,
    y: usize,
    /// The runs stored before the step.
    count: usize,
}

impl Step {
    /// Writes the step's segments as runs from `self.count` (the kept ones, compressed), their
    /// parents and run indices, and lists the segments to join one by one at `pending` onwards in
    /// the scratch; returns the count of runs kept and of segments listed.
    ///
    /// # Safety
    /// `first < segment_count`, the segment starts listed, the width after
    /// them, and the scratch sized as [`encode_rows_kernel`] sizes it; `parents_above` and
    /// `parents` with [`SLACK`](crate::low_level::x86::encode_parents_by_rank::SLACK) entries past the row's segments, `parents_above` holding the
    /// parents of the row above's; `runs` with room for eight runs from `count`.
    #[target_feature(enable = "avx2,popcnt")]
    #[inline]
    unsafe fn encode(
        &self,
        vectors: &RowVectors,
        steps: &mut SegmentSteps,
        parents_above: &[u32],
        parents: &mut [u32],
        runs: &mut [Run],
        pending: usize,
    ) -> (usize, usize) {
        debug_assert!(self.first < self.segment_count && self.count + LANES <= runs.len());
        debug_assert!(self.first + LANES <= parents.len() && pending + LANES <= steps.pending.len());
        // SAFETY: the buffers are sized (this function's contract): the loads
        // and stores below are of eight entries from a segment of the row, the gathers read
        // within the row's pixels and its zeros after them, and within the row above's parents.
        unsafe {
            let lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
            let ones = _mm256_set1_epi32(-1);
            let left = (self.segment_count - self.first) as i32;
            let segments = _mm256_cmpgt_epi32(_mm256_set1_epi32(left), lanes);
            let last = _mm256_cmpeq_epi32(_mm256_set1_epi32(left - 1), lanes);
            let starts_at = steps.starts.as_ptr().add(self.first);
            let starts = _mm256_cvtepu16_epi32(_mm_loadu_si128(starts_at.cast()));
            let widths = _mm256_sub_epi32(_mm256_cvtepu16_epi32(_mm_loadu_si128(starts_at.add(1).cast())), starts);
            // Lanes past the row's segments gather nothing (their starts are scratch).
            let pixels = _mm256_mask_i32gather_epi32::<1>(ones, steps.row.as_ptr().cast(), starts, segments);
            let colors = _mm256_and_si256(pixels, _mm256_set1_epi32(0xff));
            let colored = _mm256_andnot_si256(_mm256_cmpeq_epi32(colors, _mm256_setzero_si256()), segments);
            let kept = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_or_si256(colored, last))) as usize;
            // The same-as-above bits under each segment's first 32 pixels.
            let (half, offset) = (_mm256_srli_epi32::<5>(starts), _mm256_and_si256(starts, _mm256_set1_epi32(31)));
            let low = _mm256_permutevar8x32_epi32(vectors.same_as_above, half);
            let high = _mm256_permutevar8x32_epi32(vectors.same_as_above, _mm256_add_epi32(half, _mm256_set1_epi32(1)));
            let window = _mm256_or_si256(
                _mm256_srlv_epi32(low, offset),
                _mm256_sllv_epi32(high, _mm256_sub_epi32(_mm256_set1_epi32(32), offset)),
            );
            // A shift by 32 or more is zero: a segment of the window or longer keeps all 32 bits.
            let matching = _mm256_andnot_si256(_mm256_sllv_epi32(ones, widths), window);
            let stretch_starts = _mm256_andnot_si256(_mm256_slli_epi32::<1>(matching), matching);
            let later_stretches = _mm256_and_si256(stretch_starts, _mm256_add_epi32(stretch_starts, ones));
            let several = _mm256_xor_si256(_mm256_cmpeq_epi32(later_stretches, _mm256_setzero_si256()), ones);
            let long = _mm256_cmpgt_epi32(widths, _mm256_set1_epi32(WINDOW));
            let joined = _mm256_and_si256(colored, _mm256_or_si256(several, long));
            let joined = _mm256_movemask_ps(_mm256_castsi256_ps(joined)) as usize;
            // The first matching pixel's segment above: the row above's starts up to it, less one.
            let pixel = _mm256_add_epi32(starts, lowest_set_bits(matching));
            let (half, offset) = (_mm256_srli_epi32::<5>(pixel), _mm256_and_si256(pixel, _mm256_set1_epi32(31)));
            let starts_up_to = _mm256_and_si256(
                _mm256_permutevar8x32_epi32(vectors.starts_above, half),
                _mm256_srlv_epi32(ones, _mm256_sub_epi32(_mm256_set1_epi32(31), offset)),
            );
            let ranks =
                _mm256_add_epi32(_mm256_permutevar8x32_epi32(vectors.ranks_above, half), count_ones(starts_up_to));
            let above = _mm256_add_epi32(ranks, ones);
            let matched = _mm256_xor_si256(_mm256_cmpeq_epi32(matching, _mm256_setzero_si256()), ones);
            let before = _mm256_cvtepu8_epi32(_mm_loadl_epi64(KEPT_BEFORE[kept].as_ptr().cast()));
            let own = _mm256_add_epi32(_mm256_set1_epi32(self.count as i32), before);
            // A matched pixel is in the row: its segment above is one of the row above's.
            let parent = _mm256_mask_i32gather_epi32::<4>(own, parents_above.as_ptr().cast(), above, matched);
            _mm256_storeu_si256(parents.as_mut_ptr().add(self.first).cast(), parent);
            _mm256_storeu_si256(steps.run_indices.as_mut_ptr().add(self.first).cast(), own);
            let joined_lanes = _mm256_cvtepu8_epi32(_mm_loadl_epi64(KEPT_LANES[joined].as_ptr().cast()));
            let joined_segments = _mm256_add_epi32(joined_lanes, _mm256_set1_epi32(self.first as i32));
            _mm256_storeu_si256(steps.pending.as_mut_ptr().add(pending).cast(), joined_segments);
            // The kept runs, compressed and laid out as runs (column and row; width and colour;
            // parent; no next run).
            let order = _mm256_cvtepu8_epi32(_mm_loadl_epi64(KEPT_LANES[kept].as_ptr().cast()));
            let compress = |lanes: __m256i| _mm256_permutevar8x32_epi32(lanes, order);
            let places = compress(_mm256_or_si256(starts, _mm256_set1_epi32((self.y as i32) << 16)));
            let sizes = compress(_mm256_or_si256(widths, _mm256_slli_epi32::<16>(colors)));
            let links = compress(parent);
            let (low, high) = (_mm256_unpacklo_epi32(places, sizes), _mm256_unpackhi_epi32(places, sizes));
            let (low_links, high_links) = (_mm256_unpacklo_epi32(links, ones), _mm256_unpackhi_epi32(links, ones));
            // Runs 0 and 4, 1 and 5, 2 and 6, 3 and 7.
            let (run04, run15) = (_mm256_unpacklo_epi64(low, low_links), _mm256_unpackhi_epi64(low, low_links));
            let (run26, run37) = (_mm256_unpacklo_epi64(high, high_links), _mm256_unpackhi_epi64(high, high_links));
            let to = runs.as_mut_ptr().add(self.count).cast::<__m256i>();
            _mm256_storeu_si256(to, _mm256_permute2x128_si256::<0x20>(run04, run15));
            _mm256_storeu_si256(to.add(1), _mm256_permute2x128_si256::<0x20>(run26, run37));
            _mm256_storeu_si256(to.add(2), _mm256_permute2x128_si256::<0x31>(run04, run15));
            _mm256_storeu_si256(to.add(3), _mm256_permute2x128_si256::<0x31>(run26, run37));
            (kept.count_ones() as usize, joined.count_ones() as usize)
        }
    }
}
