//! The scalar segment loop: each row's segments from its start bits, each written as a run whether
//! or not it is kept (only the count of stored runs decides), joined to the row above through the
//! parents given to the runs of the row above (in per-pixel maps, [`PixelMaps`], or per segment,
//! found by rank, as the AVX2 build keeps them), the parent chosen by a select rather than a
//! branch. The portable encoding, the AVX2 and AVX-512 builds of it, and the reference the vector
//! loop is tested against.

use crate::low_level::flat_marks::FlatMarks;
use crate::low_level::row_masks::{LISTING_SLACK, RowMasks, bits_from_unchecked, for_each_stretch_start, low_bits};
use crate::low_level::runs::{NO_RUN, Run};
use crate::low_level::union_find::union;

/// Map entries written at once for a segment; longer segments fill the rest separately.
const FILL_SPAN: usize = 32;

/// Scratch space reused from frame to frame: the colour map's row masks, the vector loop's per-row
/// buffers, and for the scalar loop a row's segment starts and the parents given to the runs of
/// the row above and of this row.
#[derive(Debug, Clone, Default)]
pub struct RowRunMaps {
    pub(crate) masks: RowMasks,
    /// The flat marks the classification leaves when it marks as it goes.
    pub(crate) flat_marks: FlatMarks,
    /// The scalar loop's current row's segment starts, then the row width.
    pub(crate) segment_starts: Vec<u16>,
    /// The portable scalar loop's parents, per pixel.
    pub(crate) pixel_maps: PixelMaps,
    /// The AVX2 vector loop's parents, per segment.
    #[cfg(target_arch = "x86_64")]
    pub(crate) segment_parents: crate::low_level::x86::encode_parents_by_rank::SegmentParents,
    /// The AVX2 vector loop's per-row scratch.
    #[cfg(target_arch = "x86_64")]
    pub(crate) segment_steps: crate::low_level::x86::encode_segments_avx2::SegmentSteps,
    /// The AVX-512 vector loop's per-row scratch.
    #[cfg(target_arch = "x86_64")]
    pub(crate) vector_rows: crate::low_level::x86::encode_vectors::SegmentRows,
}

impl RowRunMaps {
    /// The flat marks, for a classification that marks as it goes (see
    /// [`MaskSource::FlatMarks`](crate::low_level::encode_and_connect::MaskSource::FlatMarks)).
    pub(crate) fn flat_marks_mut(&mut self) -> &mut FlatMarks {
        &mut self.flat_marks
    }
}

/// Where the segment loop keeps the parents it gives each row's runs, from row to row.
pub(crate) trait RowsOfParents {
    /// One row's view: the parents given to the row above, read, and this row's, written.
    type Row<'a>: ParentsOfRow
    where
        Self: 'a;

    /// The view for row `y` of a map `width` pixels wide, whose start words (with the zero word)
    /// are `starts`, and the row above's `starts_above` (the row's own on the first row, where
    /// nothing is read from above).
    fn row<'a>(&'a mut self, width: usize, y: usize, starts: &[u64], starts_above: &'a [u64]) -> Self::Row<'a>;
}

/// One row's parents (see [`RowsOfParents`]).
pub(crate) trait ParentsOfRow {
    /// The parent given to the run of the row above at pixel `x` of the row (any pixel on the
    /// first row, where the answer is not used).
    fn above(&self, x: usize) -> u32;

    /// Records `parent` as the parent given to the row's segment `segment` (counted from the row's
    /// first), the pixels `[start, end)`.
    fn give(&mut self, segment: usize, start: usize, end: usize, parent: u32);
}

impl<T: ParentsOfRow> ParentsOfRow for &mut T {
    #[inline(always)]
    fn above(&self, x: usize) -> u32 {
        (**self).above(x)
    }

    #[inline(always)]
    fn give(&mut self, segment: usize, start: usize, end: usize, parent: u32) {
        (**self).give(segment, start, end, parent);
    }
}

/// The parents per pixel: for each column, the parent its run was given (a run of the same region
/// that comes earlier, or the run itself), for the row above and the current row. The two maps
/// share one buffer, half a page apart: a store to one and a load from the other at the same pixel
/// must not look alike to the processor's store forwarding, which compares only the low twelve
/// address bits first.
#[derive(Debug, Clone, Default)]
pub(crate) struct PixelMaps {
    /// The maps of even rows, then of odd rows, each `map_stride` entries.
    maps: Vec<u32>,
}

/// The entries from one row's map to the other's: room for the row and `FILL_SPAN`, then as many as
/// put the second map 2 KiB past a multiple of 4 KiB from the first.
fn map_stride(width: usize) -> usize {
    (width + FILL_SPAN).next_multiple_of(1024) + 512
}

/// One row's view of [`PixelMaps`]: maps of `width + FILL_SPAN` entries.
pub(crate) struct PixelMapsRow<'a> {
    /// The parent given to the run of each pixel of the row above.
    map_above: &'a [u32],
    /// The parent given to the run of each pixel of this row, being filled.
    map: &'a mut [u32],
}

impl RowsOfParents for PixelMaps {
    type Row<'a> = PixelMapsRow<'a>;

    #[inline(always)]
    fn row<'a>(&'a mut self, width: usize, y: usize, _starts: &[u64], _starts_above: &'a [u64]) -> PixelMapsRow<'a> {
        let stride = map_stride(width);
        if self.maps.len() < 2 * stride {
            self.maps.resize(2 * stride, 0);
        }
        let (even_rows, odd_rows) = self.maps.split_at_mut(stride);
        let (even_rows, odd_rows) = (&mut even_rows[..width + FILL_SPAN], &mut odd_rows[..width + FILL_SPAN]);
        let (map_above, map) = if y.is_multiple_of(2) { (&*odd_rows, even_rows) } else { (&*even_rows, odd_rows) };
        PixelMapsRow { map_above, map }
    }
}

impl ParentsOfRow for PixelMapsRow<'_> {
    #[inline(always)]
    fn above(&self, x: usize) -> u32 {
        self.map_above[x]
    }

    /// Maps every pixel of the segment, stored or not, to `parent` (a background segment's map
    /// entries are never read), `FILL_SPAN` entries at once.
    #[inline(always)]
    fn give(&mut self, _segment: usize, start: usize, end: usize, parent: u32) {
        self.map[start..start + FILL_SPAN].copy_from_slice(&[parent; FILL_SPAN]);
        if end - start > FILL_SPAN {
            self.map[start + FILL_SPAN..end].fill(parent);
        }
    }
}

/// Encodes and joins every row of `color_map`, given its row `masks` and the segment starts listed
/// by `list_starts` (as [`crate::low_level::row_masks::list_set_bits`] does) into
/// `segment_starts`, keeping the parents in `parents`; returns the count of runs.
#[inline(always)]
pub(crate) fn encode_rows<P: RowsOfParents>(
    color_map: &[u8],
    width: usize,
    runs: &mut Vec<Run>,
    masks: &RowMasks,
    segment_starts: &mut Vec<u16>,
    parents: &mut P,
    list_starts: impl Fn(&[u64], &mut [u16]) -> usize,
) -> usize {
    segment_starts.resize(width + 1 + LISTING_SLACK, 0);
    let mut count = 0;
    for (y, row) in color_map.chunks_exact(width).enumerate() {
        if runs.len() < count + width {
            runs.resize((count + width).max(2 * runs.len()), Run::default());
        }
        let row_starts = masks.starts(y);
        let starts_above = if y > 0 { masks.starts(y - 1) } else { row_starts };
        let row_parents = parents.row(width, y, row_starts, starts_above);
        let mut encoder = RowEncoder { row, y: y as u16, same_as_above: masks.same_as_above(y), parents: row_parents };
        let segment_starts = &mut segment_starts[..];
        // The row's words without its zero word.
        let segment_count = list_starts(&row_starts[..row_starts.len() - 1], segment_starts);
        segment_starts[segment_count] = width as u16;
        let segment_starts = &segment_starts[..segment_count + 1];
        for (segment, pair) in segment_starts[..segment_count].windows(2).enumerate() {
            count += encoder.encode(runs, segment, pair[0] as usize, pair[1] as usize, count);
        }
        // The row's last segment is kept whatever its colour.
        encoder.encode(runs, segment_count - 1, segment_starts[segment_count - 1] as usize, width, count);
        count += 1;
    }
    count
}

/// Joins the segment `[start, end)` of `row` (to be run `own`) to the runs of the row above as the
/// scalar loop does, and returns its parent: for a kernel that leaves some segments to be joined
/// one by one. `same_as_above` holds the row's same-as-above words with their zero word, and
/// `parents` the parents given to the row above.
#[inline(always)]
pub(crate) fn join_one_by_one<P: ParentsOfRow>(
    row: &[u8],
    same_as_above: &[u64],
    parents: P,
    runs: &mut [Run],
    (start, end): (usize, usize),
    own: u32,
) -> u32 {
    assert!(start < end && end <= row.len() && same_as_above.len() == row.len().div_ceil(64) + 1);
    RowEncoder { row, y: 0, same_as_above, parents }.parent_from_row_above(runs, start, end, own)
}

/// One row being encoded.
struct RowEncoder<'a, P> {
    row: &'a [u8],
    y: u16,
    /// The row's same-as-above bits (all clear on the first row).
    same_as_above: &'a [u64],
    /// The parents given to the row above's runs and to this row's.
    parents: P,
}

impl<P: ParentsOfRow> RowEncoder<'_, P> {
    /// Writes the segment `[start, end)`, the row's segment `segment`, as run `index`, joined to the row above, and returns 1 when it
    /// is kept (it is not background), else 0 (the next segment overwrites it; the row's last segment
    /// is kept by the caller).
    ///
    /// Needs `start < end <= row.len()`, `index < runs.len()`, parents above (run indices below
    /// `index`) where the row above matches, and the row's same-as-above words with their zero
    /// word; `encode_rows` keeps to this, and the indexing below relies on it.
    #[inline(always)]
    fn encode(&mut self, runs: &mut [Run], segment: usize, start: usize, end: usize, index: usize) -> usize {
        debug_assert!(start < end && end <= self.row.len() && index < runs.len());
        debug_assert!(self.same_as_above.len() == self.row.len().div_ceil(64) + 1);
        // SAFETY: `start < row.len()`.
        let color = unsafe { *self.row.get_unchecked(start) };
        let own = index as u32;
        let parent = self.parent_from_row_above(runs, start, end, own);
        self.parents.give(segment, start, end, parent);
        // Written whole, once: reading back a run just written field by field would stall.
        let run = Run { x: start as u16, y: self.y, width: (end - start) as u16, color, parent, next: NO_RUN };
        // SAFETY: `index < runs.len()`.
        unsafe { *runs.get_unchecked_mut(index) = run };
        usize::from(color != 0)
    }

    /// Joins the segment `[start, end)` (to be run `own`) with the runs of the row above that overlap it
    /// and have its colour, and returns its parent (`own` when there are none). Each stretch of
    /// pixels matching the pixel above is one run above, whose parent the map holds at the stretch's
    /// first pixel. Any run of a region serves as the parent of a new run of it (the parent only has
    /// to come earlier), so the run above's own parent is taken without reading that run.
    #[inline(always)]
    fn parent_from_row_above(&self, runs: &mut [Run], start: usize, end: usize, own: u32) -> u32 {
        let length = end - start;
        // SAFETY: `start / 64 + 1` is at most the row's zero word.
        let matching = low_bits(unsafe { bits_from_unchecked(self.same_as_above, start) }, length);
        // The first stretch's run above: its parent is taken when anything matches.
        // With no match, `trailing_zeros` is 64 and the masked offset 0: a valid pixel, then ignored.
        let first = start + (matching.trailing_zeros() as usize & 63);
        let first_parent = self.parents.above(first);
        // Whether a segment matches above follows the noise of the frame: no branch can predict it.
        let parent = std::hint::select_unpredictable(matching != 0, first_parent, own);
        let stretch_starts = matching & !(matching << 1);
        let later_stretch_starts = stretch_starts & stretch_starts.wrapping_sub(1);
        if length > 64 {
            return self.join_stretches(runs, start, end, own, parent);
        }
        if later_stretch_starts == 0 {
            return parent;
        }
        self.join_later_stretches(runs, start, later_stretch_starts, parent)
    }

    /// Joins into `parent` (the first stretch's) the runs above the later stretches of a segment of at
    /// most 64 pixels from `start`, whose first pixels are the set bits of `later_stretch_starts`.
    fn join_later_stretches(
        &self,
        runs: &mut [Run],
        start: usize,
        mut later_stretch_starts: u64,
        mut parent: u32,
    ) -> u32 {
        while later_stretch_starts != 0 {
            let above_parent = self.parents.above(start + later_stretch_starts.trailing_zeros() as usize);
            later_stretch_starts &= later_stretch_starts - 1;
            if above_parent != parent {
                parent = union(runs, parent, above_parent);
            }
        }
        parent
    }

    /// The general case, for segments longer than 64 pixels: every stretch in `[start, end)`, joined
    /// one by one into `parent`.
    fn join_stretches(&self, runs: &mut [Run], start: usize, end: usize, own: u32, mut parent: u32) -> u32 {
        for_each_stretch_start(self.same_as_above, start, end, |x| {
            let above_parent = self.parents.above(x);
            if parent == own {
                parent = above_parent;
            } else if parent != above_parent {
                parent = union(runs, parent, above_parent);
            }
        });
        parent
    }
}
