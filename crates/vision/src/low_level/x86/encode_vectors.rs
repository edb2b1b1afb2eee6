//! The segment loop sixteen segments at a time, with AVX-512. Each segment of a row (from its
//! start bits) is a 32-bit vector lane: its colour, its width, the same-as-above bits under its
//! first [`WINDOW`] pixels (from the row's mask words, held in registers), and from the first of
//! those the run above it, found by counting the segment starts of the row above. The parents given
//! to the row above's segments are kept per segment, so no per-pixel map is filled. The kept runs
//! are compressed, laid out as [`Run`]s and stored four to a vector. Segments that touch more than
//! one run above, or are longer than the window, are then joined one by one, as the scalar loop
//! does, once the row's steps are done.
//!
//! Rows up to [`MAX_VECTOR_WIDTH`] pixels, whose mask words fit two registers.

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

use crate::low_level::row_masks::{LISTING_SLACK, RowMasks, bits_from, for_each_stretch_start};
use crate::low_level::runs::{NO_RUN, Run};
use crate::low_level::union_find::union;
use crate::low_level::x86::encode_segment_starts::SegmentStart;
use crate::low_level::x86::row_masks_compress::bit_places;
use crate::low_level::x86::tokens::Avx512Token;

/// The widest row the vector loop takes: its mask words and zero word fill sixteen 64-bit lanes.
pub(crate) const MAX_VECTOR_WIDTH: usize = 15 * 64;

/// Segments a step.
const LANES: usize = 16;

/// Pixels of a segment a step looks at (one 32-bit lane); longer segments are joined one by one.
const WINDOW: usize = 32;

/// Per-row scratch of the vector loop, reused from frame to frame: three pages, so that no buffer
/// crosses a page boundary wherever the allocator puts it (a vector load or store across pages is
/// many times slower, and every row's listing and steps would cross it: the time to encode the
/// same frame followed where the buffers fell).
#[derive(Debug, Clone, Default)]
pub(crate) struct SegmentRows {
    pages: Vec<Page>,
    /// The current row's steps with segments to join one by one.
    pending: Vec<PendingJoins>,
}

/// A page of scratch.
#[repr(C, align(4096))]
#[derive(Debug, Clone, Copy)]
struct Page([u8; PAGE]);

/// The bytes of a [`Page`].
const PAGE: usize = 4096;

/// The vector loop's buffers for one frame, laid out in the pages of [`SegmentRows`].
struct RowBuffers<'a> {
    /// The current row's segment starts, then its width, a byte or 16 bits each (page 0, first
    /// half).
    segment_starts: &'a mut [u8],
    /// The colour of each segment of the current row (page 0, third quarter).
    colors: &'a mut [u8],
    /// The segments before each 32-bit half of a mask word, of the even rows, then of the odd rows
    /// (page 0, last quarter).
    ranks: &'a mut [[u32; 32]],
    /// The parent given to each segment of the even rows, then of the odd rows (pages 1 and 2).
    parents: [&'a mut [u32]; 2],
    /// The current row's steps with segments to join one by one, one entry a step.
    pending: &'a mut [PendingJoins],
}

impl SegmentRows {
    /// The buffers, each with room for rows of up to [`MAX_VECTOR_WIDTH`] pixels: segment starts for
    /// the row's and [`LISTING_SLACK`] more as 16-bit entries (as bytes, for rows of at most 255
    /// pixels and 64 more), colours for 64 more (whole-word stores), parents for 32 more (the
    /// register window read from any segment's).
    fn buffers(&mut self) -> RowBuffers<'_> {
        const { assert!(2 * (MAX_VECTOR_WIDTH + 1 + LISTING_SLACK) <= PAGE / 2 && u8::WIDEST_ROW + 1 + 64 <= PAGE / 2) };
        const { assert!(MAX_VECTOR_WIDTH + 64 <= PAGE / 4 && 4 * (MAX_VECTOR_WIDTH + 32) <= PAGE) };
        if self.pages.len() < 3 {
            self.pages.resize(3, Page([0; PAGE]));
        }
        self.pending.resize(MAX_VECTOR_WIDTH.div_ceil(LANES), PendingJoins::default());
        let [first, even, odd] = &mut self.pages[..] else { unreachable!("three pages") };
        let (starts, rest) = first.0.split_at_mut(PAGE / 2);
        let (colors, ranks) = rest.split_at_mut(PAGE / 4);
        RowBuffers {
            segment_starts: starts,
            colors,
            ranks: words_of::<u32>(&mut ranks[..2 * 32 * 4]).as_chunks_mut().0,
            parents: [words_of(&mut even.0), words_of(&mut odd.0)],
            pending: &mut self.pending,
        }
    }
}

/// Plain integers: every bit pattern is one.
trait Word: Copy {}
impl Word for u8 {}
impl Word for u16 {}
impl Word for u32 {}

/// `bytes` as `T`s, `bytes` being aligned for `T` and a whole number of them.
fn words_of<T: Word>(bytes: &mut [u8]) -> &mut [T] {
    // SAFETY: every bit pattern is a valid `T` (a plain integer).
    let (before, words, after) = unsafe { bytes.align_to_mut::<T>() };
    assert!(before.is_empty() && after.is_empty(), "page buffers are aligned and whole");
    words
}

/// One row's start words and segment counts, as the lookups of the loop read them.
#[derive(Clone, Copy)]
struct RowWords {
    /// The mask words as 32-bit halves 0-15 and 16-31 (zero past the row's).
    words: (__m512i, __m512i),
    /// Segments before each half.
    ranks: (__m512i, __m512i),
}

/// The 32-bit halves (or their counts) at the half indices of `index` (each below 32).
#[inline(always)]
fn pick(pair: (__m512i, __m512i), index: __m512i) -> __m512i {
    // SAFETY: AVX-512 F is present wherever the loop runs; no memory is touched.
    unsafe { _mm512_permutex2var_epi32(pair.0, index, pair.1) }
}

/// The masks of bits 0 to `b`, for `b` from 0 to 31.
const LOW_BITS: [u32; 32] = {
    let mut masks = [0; 32];
    let mut bit = 0;
    while bit < 32 {
        masks[bit] = ((2u64 << bit) - 1) as u32;
        bit += 1;
    }
    masks
};

/// In each lane, the mask of bits 0 to `b`, `b` being the lane's low five bits: from a table, by
/// one shuffle of two registers. A variable shift would take the port that bounds the steps.
#[inline(always)]
fn low_bits_up_to(bits: __m512i) -> __m512i {
    // SAFETY: AVX-512 F is present wherever the loop runs; the loads read the table's two halves.
    unsafe {
        let table = LOW_BITS.as_ptr();
        _mm512_permutex2var_epi32(_mm512_loadu_si512(table.cast()), bits, _mm512_loadu_si512(table.add(16).cast()))
    }
}

/// Encodes and joins every row of a colour map no wider than [`MAX_VECTOR_WIDTH`], given its
/// masks, as the scalar segment loop does; returns the count of runs. Rows of at most 255 pixels
/// list their segment starts as bytes, which encodes a real frame faster than 16-bit starts.
pub(crate) fn encode_rows_with_vectors(
    token: Avx512Token,
    color_map: &[u8],
    width: usize,
    runs: &mut Vec<Run>,
    masks: &RowMasks,
    rows: &mut SegmentRows,
) -> usize {
    let _ = token;
    // SAFETY: the token proves the features of the AVX-512 level, which are the loop's.
    unsafe {
        if width <= u8::WIDEST_ROW {
            encode_rows::<u8>(color_map, width, runs, masks, rows)
        } else {
            encode_rows::<u16>(color_map, width, runs, masks, rows)
        }
    }
}

/// [`encode_rows_with_vectors`] with segment starts listed as `S`, which holds the rows' pixels.
///
/// # Safety
/// The features of the AVX-512 level ([`Avx512Token`]) must be present.
#[target_feature(enable = "avx2,bmi1,bmi2,popcnt,avx512f,avx512bw,avx512vpopcntdq,avx512vbmi,avx512vbmi2")]
unsafe fn encode_rows<S: SegmentStart + Word>(
    color_map: &[u8],
    width: usize,
    runs: &mut Vec<Run>,
    masks: &RowMasks,
    rows: &mut SegmentRows,
) -> usize {
    assert!(width > 0 && width <= MAX_VECTOR_WIDTH.min(S::WIDEST_ROW) && color_map.len().is_multiple_of(width));
    let RowBuffers { segment_starts, colors, ranks, parents: [even, odd], pending } = rows.buffers();
    let segment_starts = words_of::<S>(segment_starts);
    let mut count = 0;
    for (y, row) in color_map.chunks_exact(width).enumerate() {
        if runs.len() < count + width + LANES {
            runs.resize((count + width + LANES).max(2 * runs.len()), Run::default());
        }
        let starts = masks.starts(y);
        // SAFETY: the features are present (this function's contract).
        let segment_count = unsafe { list_row(starts, row, segment_starts, &mut ranks[y % 2], colors) };
        segment_starts[segment_count] = S::of_width(width);
        // The first row has nothing above: no segment matches, and the row itself stands for the
        // row above where counts are taken but not used.
        let (starts_above, ranks_above) =
            if y > 0 { (masks.starts(y - 1), &ranks[(y + 1) % 2]) } else { (starts, &ranks[0]) };
        let same_as_above_row = masks.same_as_above(y);
        let (parents_above, parents) = if y % 2 == 0 { (&*odd, &mut *even) } else { (&*even, &mut *odd) };
        let row_encoder = VectorRow {
            y: y as u16,
            segment_count,
            same_as_above: load_words(same_as_above_row),
            same_as_above_row,
            above: RowWords::load(starts_above, ranks_above),
            starts_above,
            ranks_above,
            parents_above,
        };
        let mut pending_count = 0;
        for first in (0..segment_count).step_by(LANES) {
            // SAFETY: the features are present; the buffers have the sizes checked or given above.
            let step = unsafe { row_encoder.encode_lanes(runs, segment_starts, colors, first, parents, count) };
            pending[pending_count] = step.joins;
            pending_count += usize::from(step.joins.lanes != 0);
            count = step.count;
        }
        // SAFETY: the features are present (this function's contract); the entries are the row's
        // steps', whose joined lanes `encode_lanes` takes from the valid, kept lanes.
        unsafe { row_encoder.join_pending(runs, segment_starts, parents, &pending[..pending_count]) };
    }
    count
}

/// A step's segments to be joined one by one once the row's steps are done.
#[derive(Debug, Clone, Copy, Default)]
struct PendingJoins {
    /// The runs before the step's: its first kept segment's run index.
    count: u32,
    /// The step's first segment in the row.
    first: u16,
    /// The lanes to join (all kept).
    lanes: u16,
    /// The lanes kept as runs.
    kept: u16,
}

/// What [`VectorRow::encode_lanes`] leaves: the new count of runs, and the segments to join one
/// by one after the row's steps.
struct EncodedStep {
    count: usize,
    joins: PendingJoins,
}

/// Loads a row's mask words (with its zero word, at most sixteen) into two registers.
#[inline(always)]
fn load_words(words: &[u64]) -> (__m512i, __m512i) {
    assert!(words.len() <= 16);
    let low = ((1u32 << words.len().min(8)) - 1) as u8;
    let high = ((1u32 << words.len().saturating_sub(8)) - 1) as u8;
    // SAFETY: the masks select words of the slice only; AVX-512 F is present wherever this runs.
    unsafe {
        (
            _mm512_maskz_loadu_epi64(low, words.as_ptr().cast()),
            _mm512_maskz_loadu_epi64(high, words.as_ptr().wrapping_add(8).cast()),
        )
    }
}

/// Lists the row's segments from its start words (with the zero word): their starts, in order,
/// to the front of `segment_starts` (with [`LISTING_SLACK`] more entries of room), their colours
/// likewise to `colors` (with 64 more), and the count of segments before each 32-bit half of the
/// words to `ranks`; returns the count of segments. One byte compress a word gives both the
/// starts' places and, by a byte permute of the word's pixels, their colours.
///
/// # Safety
/// AVX-512 F, BW, VBMI and VBMI2 must be present.
#[target_feature(enable = "avx2,popcnt,avx512f,avx512bw,avx512vbmi,avx512vbmi2")]
#[inline]
unsafe fn list_row<S: SegmentStart>(
    starts: &[u64],
    row: &[u8],
    segment_starts: &mut [S],
    ranks: &mut [u32; 32],
    colors: &mut [u8],
) -> usize {
    let places = bit_places();
    let mut before = 0;
    for (word_index, &word) in starts.iter().enumerate() {
        ranks[2 * word_index] = before;
        ranks[2 * word_index + 1] = before + (word as u32).count_ones();
        if word_index * 64 < row.len() {
            let pixels = (row.len() - word_index * 64).min(64);
            let in_row = if pixels == 64 { u64::MAX } else { (1u64 << pixels) - 1 };
            assert!(before as usize + 64 <= colors.len(), "no room to list colours");
            // SAFETY: the features are present (this function's contract); the mask selects
            // pixels of the row only, and `colors` has 64 entries from `before` (checked above).
            unsafe {
                let listed = _mm512_maskz_compress_epi8(word, places);
                S::store_places(listed, word, 64 * word_index, segment_starts, before as usize);
                let bytes = _mm512_maskz_loadu_epi8(in_row, row.as_ptr().add(word_index * 64).cast());
                let firsts = _mm512_permutexvar_epi8(listed, bytes);
                _mm512_storeu_si512(colors.as_mut_ptr().add(before as usize).cast(), firsts);
            }
        }
        before += word.count_ones();
    }
    before as usize
}

impl RowWords {
    /// A row's start words and the counts [`list_row`] wrote. Loaded a row
    /// after the counts are written: loaded at once, the vector would wait for the scalar stores.
    #[inline(always)]
    fn load(starts: &[u64], ranks: &[u32; 32]) -> RowWords {
        // SAFETY: 32 counts into two registers of sixteen lanes; AVX-512 F is present wherever the
        // loop runs.
        let ranks =
            unsafe { (_mm512_loadu_si512(ranks.as_ptr().cast()), _mm512_loadu_si512(ranks.as_ptr().add(16).cast())) };
        RowWords { words: load_words(starts), ranks }
    }
}

/// A row being encoded, with what it needs of the row above.
struct VectorRow<'a> {
    y: u16,
    segment_count: usize,
    /// The row's same-as-above words, in registers and in memory.
    same_as_above: (__m512i, __m512i),
    same_as_above_row: &'a [u64],
    /// The row above's start words and counts, in registers.
    above: RowWords,
    /// The same, in memory, for the segments joined one by one.
    starts_above: &'a [u64],
    ranks_above: &'a [u32; 32],
    /// The parent given to each segment of the row above.
    parents_above: &'a [u32],
}

impl VectorRow<'_> {
    /// Encodes the segments `first..first + 16` of the row (those that exist), storing the kept
    /// ones as runs from `count`, and returns the new count. Each segment's parent is also written to
    /// `parents`.
    ///
    /// # Safety
    /// The features of the AVX-512 level must be present; `segment_starts` must hold the row's
    /// starts and width and be readable 17 entries from `first`, `colors` the row's colours and be
    /// readable 16 entries from `first`, `parents` have 16 entries past the row's segments, and `runs`
    /// 16 entries from `count`.
    #[target_feature(enable = "avx2,bmi1,bmi2,popcnt,avx512f,avx512bw,avx512vpopcntdq,avx512vbmi2")]
    #[inline]
    unsafe fn encode_lanes<S: SegmentStart>(
        &self,
        runs: &mut [Run],
        segment_starts: &[S],
        colors: &[u8],
        first: usize,
        parents: &mut [u32],
        count: usize,
    ) -> EncodedStep {
        let lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
        let present = self.segment_count - first;
        let valid: __mmask16 = if present >= LANES { u16::MAX } else { (1u16 << present) - 1 };
        assert!(first + LANES < segment_starts.len() && first + LANES <= parents.len());
        assert!(count + LANES <= runs.len() && first + LANES <= colors.len());
        // SAFETY: checked just above; lanes past the row's segments are not valid.
        let (starts, ends, colors) = unsafe {
            (
                S::sixteen_from(segment_starts, first),
                S::sixteen_from(segment_starts, first + 1),
                _mm512_cvtepu8_epi32(_mm_loadu_si128(colors.as_ptr().add(first).cast())),
            )
        };
        let widths = _mm512_sub_epi32(ends, starts);
        let last_of_row: __mmask16 = if present <= LANES { 1 << (present - 1) } else { 0 };
        let kept = (_mm512_test_epi32_mask(colors, colors) | last_of_row) & valid;

        let Matches { matched, several, rank_above } = self.match_segments(starts, widths);
        let matched = matched & valid;
        let long = _mm512_mask_cmpgt_epu32_mask(valid, widths, _mm512_set1_epi32(WINDOW as i32));
        let one_by_one = (several & matched) | long;

        // Each kept segment's run index, and its parent: the run above's, or itself. With no
        // background segment in the step (as in most frames) every lane is kept in place.
        let all_kept = kept == valid;
        let ranks_kept = if all_kept { lanes } else { _mm512_maskz_expand_epi32(kept, lanes) };
        let own = _mm512_add_epi32(ranks_kept, _mm512_set1_epi32(count as i32));
        let parent_lanes = self.parents_above_at(rank_above, matched, own);
        // SAFETY: `parents` has 16 entries from `first` (checked above).
        unsafe { _mm512_storeu_si512(parents.as_mut_ptr().add(first).cast(), parent_lanes) };

        // The kept runs, in order, as four words each: x and y, width and colour, parent, next.
        const {
            use std::mem::offset_of;
            assert!(offset_of!(Run, x) == 0 && offset_of!(Run, y) == 2 && offset_of!(Run, width) == 4);
            assert!(offset_of!(Run, color) == 6 && offset_of!(Run, parent) == 8 && offset_of!(Run, next) == 12);
            assert!(size_of::<Run>() == 16);
        }
        let compress = |lanes: __m512i| if all_kept { lanes } else { _mm512_maskz_compress_epi32(kept, lanes) };
        let positions = compress(_mm512_or_si512(starts, _mm512_set1_epi32((self.y as i32) << 16)));
        let sizes = compress(_mm512_or_si512(widths, _mm512_slli_epi32::<16>(colors)));
        let parents_kept = compress(parent_lanes);
        // Pairs of words per run, eight runs a vector: position and size, then parent and no next.
        let (first_eight, last_eight) = (
            _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23),
            _mm512_setr_epi32(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31),
        );
        let no_runs = _mm512_set1_epi32(NO_RUN as i32);
        let fronts = (
            _mm512_permutex2var_epi32(positions, first_eight, sizes),
            _mm512_permutex2var_epi32(positions, last_eight, sizes),
        );
        let backs = (
            _mm512_mask_permutexvar_epi32(no_runs, 0x5555, first_eight, parents_kept),
            _mm512_mask_permutexvar_epi32(no_runs, 0x5555, last_eight, parents_kept),
        );
        let (first_four, last_four) =
            (_mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11), _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15));
        // SAFETY: `runs` has 16 entries from `count` (checked above); a run's sixteen bytes are its
        // four words (`Run` is `repr(C)`), the padding byte written as zero.
        unsafe {
            let out = runs.as_mut_ptr().add(count).cast::<__m512i>();
            _mm512_storeu_si512(out, _mm512_permutex2var_epi64(fronts.0, first_four, backs.0));
            _mm512_storeu_si512(out.add(1), _mm512_permutex2var_epi64(fronts.0, last_four, backs.0));
            _mm512_storeu_si512(out.add(2), _mm512_permutex2var_epi64(fronts.1, first_four, backs.1));
            _mm512_storeu_si512(out.add(3), _mm512_permutex2var_epi64(fronts.1, last_four, backs.1));
        }
        // A segment joined one by one that is not kept is background, which matches nothing.
        let joins = PendingJoins { count: count as u32, first: first as u16, lanes: one_by_one & kept, kept };
        EncodedStep { count: count + kept.count_ones() as usize, joins }
    }

    /// For the step's segments (lanes of starts and widths): which have pixels matching the pixel
    /// above within their first [`WINDOW`], which of those touch more than one run above there,
    /// where the later ones start, and the segment index in the row above of the first match's run
    /// (of the run above the first pixel, where nothing matches).
    #[inline(always)]
    fn match_segments(&self, starts: __m512i, widths: __m512i) -> Matches {
        // SAFETY: AVX-512 F and VPOPCNTDQ are present wherever the loop runs; no memory is touched.
        unsafe {
            let ones = _mm512_set1_epi32(-1);
            let half = _mm512_srli_epi32::<5>(starts);
            let next_half = _mm512_add_epi32(half, _mm512_set1_epi32(1));
            // The two halves as one 64-bit value shifted right by the start's bit (the count is
            // taken modulo 32).
            let window =
                _mm512_shrdv_epi32(pick(self.same_as_above, half), pick(self.same_as_above, next_half), starts);
            // The low `width` bits, all 32 for a segment of 32 pixels or more.
            let last_bit = _mm512_min_epu32(_mm512_add_epi32(widths, ones), _mm512_set1_epi32(31));
            let within_segment = low_bits_up_to(last_bit);
            let matching = _mm512_and_si512(within_segment, window);
            let matched = _mm512_test_epi32_mask(matching, matching);
            let stretch_starts = _mm512_andnot_si512(_mm512_add_epi32(matching, matching), matching);
            // Hidden, the lowest stretch start is cleared by an add and an `and`: seen through, the
            // compiler tests for more than one by a popcount, which takes the port the steps wait
            // on (encoding slower).
            let later = _mm512_and_si512(stretch_starts, opaque_lanes(_mm512_add_epi32(stretch_starts, ones)));
            let several = _mm512_test_epi32_mask(later, later);
            // The first match's offset counts the bits below the lowest set bit; an unmatched lane
            // takes its first pixel.
            let below_lowest = _mm512_andnot_si512(matching, _mm512_add_epi32(matching, ones));
            let first_match = _mm512_mask_add_epi32(starts, matched, starts, _mm512_popcnt_epi32(below_lowest));
            // The run above is the segment holding that pixel: count the starts up to it.
            let above_half = _mm512_srli_epi32::<5>(first_match);
            // Bits 0 to the pixel's own in its half.
            let up_to = low_bits_up_to(first_match);
            let starts_up_to = _mm512_popcnt_epi32(_mm512_and_si512(pick(self.above.words, above_half), up_to));
            let rank_above = _mm512_add_epi32(pick(self.above.ranks, above_half), _mm512_add_epi32(starts_up_to, ones));
            Matches { matched, several, rank_above }
        }
    }

    /// Joins the segments of the row's `pending` steps one by one with every run above they touch,
    /// in order, as the scalar loop's `join_stretches` and `join_later_stretches` do (written out
    /// again here rather than shared through a lookup closure, which the compiler then leaves out
    /// of line, slower): a segment with the runs above its later stretches (its
    /// first stretch's gave its parent, or gives it if that stretch starts past the window), all
    /// its stretches taken from one word up to 64 pixels, stretch by stretch beyond. Each segment
    /// starts from the parent its step gave it in `parents` (the first stretch's run above's, or
    /// its own), and its parent once joined is written back there and to its run.
    ///
    /// The joins wait for the row's steps: their branches, which no predictor learns, resolve
    /// only once a step's parents are known, and inside the steps each misprediction also threw
    /// away the next step's work (waiting, encoding is faster). No step reads
    /// what a join writes (the runs' parents), so the unions are the same, in the same order.
    ///
    /// # Safety
    /// POPCNT, BMI1 and BMI2 must be present; `pending` must be what this row's steps left, whose
    /// lanes are segments of the row and kept runs.
    #[target_feature(enable = "popcnt,bmi1,bmi2")]
    unsafe fn join_pending<S: SegmentStart>(
        &self,
        runs: &mut [Run],
        segment_starts: &[S],
        parents: &mut [u32],
        pending: &[PendingJoins],
    ) {
        // Every joined segment is one of the row's, whose starts end with the row's width, and
        // every joined run one of those just stored (checked once a row: the lanes' accesses
        // below go unchecked).
        assert!(self.segment_count < segment_starts.len() && self.segment_count + LANES <= parents.len());
        assert!(pending.last().is_none_or(|last| last.count as usize + LANES <= runs.len()));
        assert!(segment_starts[self.segment_count].into() <= 64 * (self.starts_above.len() - 1), "a row's width");
        const { assert!(MAX_VECTOR_WIDTH <= 32 * 32) };
        for step in pending {
            let mut remaining = step.lanes;
            while remaining != 0 {
                let lane = remaining.trailing_zeros();
                remaining &= remaining - 1;
                let segment = step.first as usize + lane as usize;
                let own = step.count + (step.kept & ((1 << lane) - 1)).count_ones();
                // SAFETY: the step's lanes are segments of the row (this function's contract),
                // and the row's starts hold one more entry than its segments (checked above).
                let (start, end, mut parent) = unsafe {
                    (
                        (*segment_starts.get_unchecked(segment)).into(),
                        (*segment_starts.get_unchecked(segment + 1)).into(),
                        *parents.get_unchecked(segment),
                    )
                };
                let length = end - start;
                if length > 64 {
                    for_each_stretch_start(self.same_as_above_row, start, end, |x| {
                        // SAFETY: BMI2 is present (this function's contract); a stretch of the
                        // segment starts at a pixel of the row.
                        let above_parent = unsafe { self.parent_above_at(x) };
                        if parent == own {
                            parent = above_parent;
                        } else if parent != above_parent {
                            parent = union(runs, parent, above_parent);
                        }
                    });
                } else {
                    // All the segment's stretches, in one word: the row's words end with a zero word.
                    // (`bzhi` keeps all 64 bits for a length of 64.)
                    let matching = _bzhi_u64(bits_from(self.same_as_above_row, start), length as u32);
                    let stretch_starts = matching & !(matching << 1);
                    // Unmatched in the window, the first stretch (if any) gives the parent.
                    if parent == own && stretch_starts != 0 {
                        // SAFETY: as below.
                        parent = unsafe { self.parent_above_at(start + stretch_starts.trailing_zeros() as usize) };
                    }
                    let mut later = stretch_starts & stretch_starts.wrapping_sub(1);
                    while later != 0 {
                        // SAFETY: BMI2 is present (this function's contract); a stretch of the
                        // segment starts at a pixel of the row.
                        let above_parent = unsafe { self.parent_above_at(start + later.trailing_zeros() as usize) };
                        later &= later - 1;
                        if above_parent != parent {
                            parent = union(runs, parent, above_parent);
                        }
                    }
                }
                // SAFETY: the segment is one of the row's, its run one of the step's (checked
                // above).
                unsafe {
                    *parents.get_unchecked_mut(segment) = parent;
                    runs.get_unchecked_mut(own as usize).parent = parent;
                }
            }
        }
    }

    /// The parents given to the runs above of rank `ranks` in the `matched` lanes, `own` in the
    /// others. The ranks grow from lane to lane (an unmatched lane's is the run above its first
    /// pixel), so the runs above the step's segments are all at or right of the first lane's, and
    /// usually within 32 runs of it: those are picked from two registers, and only a step that
    /// reaches further gathers from memory.
    #[inline(always)]
    fn parents_above_at(&self, ranks: __m512i, matched: __mmask16, own: __m512i) -> __m512i {
        // SAFETY: AVX-512 F is present wherever the loop runs; no memory is touched.
        let base = unsafe { _mm_cvtsi128_si32(_mm512_castsi512_si128(ranks)) } as u32 as usize;
        assert!(base + 32 <= self.parents_above.len());
        // SAFETY: AVX-512 F is present wherever the loop runs; the 32 entries from `base` are in
        // bounds (checked above), and the matched lanes' ranks are segments of the row above.
        unsafe {
            let offsets = _mm512_sub_epi32(ranks, _mm512_set1_epi32(base as i32));
            if _mm512_mask_cmpgt_epu32_mask(matched, offsets, _mm512_set1_epi32(31)) != 0 {
                return _mm512_mask_i32gather_epi32::<4>(own, matched, ranks, self.parents_above.as_ptr().cast());
            }
            let window = self.parents_above.as_ptr().add(base);
            let picked = _mm512_permutex2var_epi32(
                _mm512_loadu_si512(window.cast()),
                offsets,
                _mm512_loadu_si512(window.add(16).cast()),
            );
            _mm512_mask_blend_epi32(matched, own, picked)
        }
    }

    /// The parent given to the run above pixel `x`: that of the segment of the row above holding
    /// it, the count of the row above's segment starts up to `x`, less one. Unchecked: the joins
    /// one by one take this for each stretch, and bounds checks made a tenth of their work. The
    /// starts are read as the 32-bit half holding `x` and cut above it by one BMI2 `bzhi`: taken
    /// from their 64-bit word by a shift and a mask made from `x`, the lookup was nine
    /// instructions longer, and the joins slower on every real frame.
    ///
    /// # Safety
    /// BMI2 must be present, and `x` be a pixel of the row (below its width).
    #[inline(always)]
    unsafe fn parent_above_at(&self, x: usize) -> u32 {
        debug_assert!(x < 64 * (self.starts_above.len() - 1) && x < 32 * self.ranks_above.len());
        // SAFETY: the row above's start words cover the row, with a zero word after; its counts
        // cover the widest row (`MAX_VECTOR_WIDTH`); its first pixel starts a segment, so at least
        // one start is counted, and the segment found is one of the row above's, whose parents
        // are all given.
        unsafe {
            // The words' 32-bit halves in order (x86-64 is little-endian).
            let half = *self.starts_above.as_ptr().cast::<u32>().add(x / 32);
            let up_to_x = _bzhi_u32(half, (x % 32) as u32 + 1);
            let rank = *self.ranks_above.get_unchecked(x / 32) + up_to_x.count_ones() - 1;
            *self.parents_above.get_unchecked(rank as usize)
        }
    }
}

/// `lanes`, hidden from the compiler by an empty instruction that takes and returns them in a
/// register.
#[target_feature(enable = "avx512f")]
#[inline]
fn opaque_lanes(mut lanes: __m512i) -> __m512i {
    // SAFETY: the instruction is empty: it reads and writes nothing but the register.
    unsafe { std::arch::asm!("/* {0} */", inout(zmm_reg) lanes, options(pure, nomem, nostack, preserves_flags)) };
    lanes
}

/// What [`VectorRow::match_segments`] finds.
struct Matches {
    matched: __mmask16,
    several: __mmask16,
    rank_above: __m512i,
}
