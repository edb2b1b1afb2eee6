//! Run-length encoding with connected components: each row of the colour map becomes runs, and
//! each new run is joined to the overlapping same-colour runs of the row above (4-connectivity) by
//! a tree union-find kept in place in the runs' `parent` fields; a last pass points every run at
//! its region's root (in the segmenter, region extraction does that on its own pass).
//!
//! Real frames change colour every few pixels, and a mispredicted branch costs about as much as a
//! segment's work, so the common path avoids branches on pixel data: the segment starts and the
//! pixels that match the pixel above are bit masks made for the whole frame at once, every segment
//! is written and only the count of stored runs decides whether it stays, and the parent from the
//! row above is chosen by a select rather than a branch. On processors with the AVX-512 the vector
//! loop needs, rows up to 960 pixels are encoded sixteen segments at a time instead
//! (`segment_vectors`); this file's loop is the scalar one, and the reference the vector one is
//! tested against.

use crate::flat_marks::FlatMarks;
#[cfg(target_arch = "x86_64")]
use crate::row_masks::list_set_bits_avx512;
use crate::row_masks::{LISTING_SLACK, RowMasks, bits_from_unchecked, for_each_stretch_start, list_set_bits, low_bits};
use crate::{NO_RUN, Run};

/// Map entries written at once for a segment; longer segments fill the rest separately.
const FILL_SPAN: usize = 16;

/// Scratch space reused from frame to frame: the colour map's row masks, the vector loop's per-row
/// buffers, and for the scalar loop a row's segment starts and per-pixel maps of the row above and
/// the current row (for each column, the parent its run was given: a run of the same region that
/// comes earlier, or the run itself). The two maps share one buffer, half a page apart: a store to
/// one and a load from the other at the same pixel must not look alike to the processor's store
/// forwarding, which compares only the low twelve address bits first.
#[derive(Debug, Clone, Default)]
pub struct RowRunMaps {
    masks: RowMasks,
    /// The flat marks the classification leaves when it marks as it goes.
    flat_marks: FlatMarks,
    /// The scalar loop's current row's segment starts, then the row width.
    segment_starts: Vec<u16>,
    /// The maps of even rows, then of odd rows, each `map_stride` entries.
    maps: Vec<u32>,
    /// The vector loop's per-row scratch.
    #[cfg(target_arch = "x86_64")]
    vector_rows: crate::segment_vectors::SegmentRows,
}

impl RowRunMaps {
    /// The flat marks, for a classification that marks as it goes (see [`MaskSource::FlatMarks`]).
    pub(crate) fn flat_marks_mut(&mut self) -> &mut FlatMarks {
        &mut self.flat_marks
    }
}

/// The entries from one row's map to the other's: room for the row and `FILL_SPAN`, then as many as
/// put the second map 2 KiB past a multiple of 4 KiB from the first.
fn map_stride(width: usize) -> usize {
    (width + FILL_SPAN).next_multiple_of(1024) + 512
}

/// Encodes a `width x height` colour map into the front of `runs` and connects them; returns how many
/// runs there are. `runs` is a buffer: it grows as needed and is never shrunk, and entries past the
/// returned count are scratch.
///
/// Background runs are not stored, except the last run of each row, which always is, so every row
/// has at least one run. Afterwards each run's `parent` is its region's root: the lowest-indexed run
/// of its 4-connected, same-colour region (background runs are their own roots).
pub fn encode_and_connect(
    color_map: &[u8],
    width: usize,
    height: usize,
    runs: &mut Vec<Run>,
    maps: &mut RowRunMaps,
) -> usize {
    let count = encode_and_join(color_map, width, height, runs, maps);
    for index in 0..count {
        let parent = runs[index].parent as usize;
        runs[index].parent = runs[parent].parent;
    }
    count
}

/// As [`encode_and_connect`], but leaves each region a tree: every run's `parent` is a run of its
/// region that comes before it (or itself, for the root), and following parents leads to the root.
pub(crate) fn encode_and_join(
    color_map: &[u8],
    width: usize,
    height: usize,
    runs: &mut Vec<Run>,
    maps: &mut RowRunMaps,
) -> usize {
    encode_and_join_with(color_map, width, height, runs, maps, MaskSource::ColorMap)
}

/// Where the segment loop's row masks come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum MaskSource {
    /// Marked from the colour map.
    ColorMap,
    /// Made from the flat marks (`RowRunMaps::flat_marks_mut`) that the classification made as it
    /// wrote the colour map.
    FlatMarks,
}

/// As [`encode_and_join`], with the row masks from `masks`.
pub(crate) fn encode_and_join_with(
    color_map: &[u8],
    width: usize,
    height: usize,
    runs: &mut Vec<Run>,
    maps: &mut RowRunMaps,
    masks: MaskSource,
) -> usize {
    SegmentLoop::fastest().encode_and_join(color_map, width, height, runs, maps, masks)
}

/// The builds of the segment loop: the same code, compiled for what the processor has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum SegmentLoop {
    /// Sixteen segments a step with AVX-512 (F, BW, VPOPCNTDQ, VBMI, VBMI2) for rows up to
    /// [`MAX_VECTOR_WIDTH`](crate::segment_vectors::MAX_VECTOR_WIDTH) pixels; the `Avx512` build
    /// for wider ones.
    #[cfg(target_arch = "x86_64")]
    Vectors,
    /// BMI1, BMI2, AVX2, POPCNT and AVX-512 F, BW and VBMI2.
    #[cfg(target_arch = "x86_64")]
    Avx512,
    /// BMI1, BMI2 and AVX2.
    #[cfg(target_arch = "x86_64")]
    BitInstructions,
    /// Any processor.
    Portable,
}

impl SegmentLoop {
    /// Every build, fastest first.
    const ALL: &[SegmentLoop] = &[
        #[cfg(target_arch = "x86_64")]
        SegmentLoop::Vectors,
        #[cfg(target_arch = "x86_64")]
        SegmentLoop::Avx512,
        #[cfg(target_arch = "x86_64")]
        SegmentLoop::BitInstructions,
        SegmentLoop::Portable,
    ];

    /// Whether this processor can run the build.
    fn is_supported(self) -> bool {
        match self {
            #[cfg(target_arch = "x86_64")]
            SegmentLoop::Vectors => SegmentLoop::Avx512.is_supported() && crate::segment_vectors::vectors_available(),
            #[cfg(target_arch = "x86_64")]
            SegmentLoop::Avx512 => {
                SegmentLoop::BitInstructions.is_supported()
                    && is_x86_feature_detected!("popcnt")
                    && is_x86_feature_detected!("avx512f")
                    && is_x86_feature_detected!("avx512bw")
                    && is_x86_feature_detected!("avx512vbmi2")
            }
            #[cfg(target_arch = "x86_64")]
            SegmentLoop::BitInstructions => {
                is_x86_feature_detected!("bmi1") && is_x86_feature_detected!("bmi2") && is_x86_feature_detected!("avx2")
            }
            SegmentLoop::Portable => true,
        }
    }

    /// The fastest build this processor can run.
    fn fastest() -> SegmentLoop {
        SegmentLoop::ALL.iter().copied().find(|build| build.is_supported()).unwrap_or(SegmentLoop::Portable)
    }

    /// [`encode_and_join`] by this build, which must be supported.
    fn encode_and_join(
        self,
        color_map: &[u8],
        width: usize,
        height: usize,
        runs: &mut Vec<Run>,
        maps: &mut RowRunMaps,
        masks: MaskSource,
    ) -> usize {
        assert!(self.is_supported(), "{self:?} segment loop on a processor without it");
        assert_eq!(color_map.len(), width * height, "colour map size must match width x height");
        if color_map.is_empty() {
            return 0;
        }
        match masks {
            MaskSource::ColorMap => maps.masks.compute(color_map, width, height),
            MaskSource::FlatMarks => maps.flat_marks.fill_rows(width, height, &mut maps.masks),
        }
        match self {
            // SAFETY: the features are present (checked above), and the row fits the loop.
            #[cfg(target_arch = "x86_64")]
            SegmentLoop::Vectors if width <= crate::segment_vectors::MAX_VECTOR_WIDTH => unsafe {
                crate::segment_vectors::encode_rows_with_vectors(
                    color_map,
                    width,
                    runs,
                    &maps.masks,
                    &mut maps.vector_rows,
                )
            },
            // SAFETY: the features are present (checked above).
            #[cfg(target_arch = "x86_64")]
            SegmentLoop::Avx512 | SegmentLoop::Vectors => unsafe {
                encode_rows_with_avx512(color_map, width, runs, maps)
            },
            // SAFETY: as above.
            #[cfg(target_arch = "x86_64")]
            SegmentLoop::BitInstructions => unsafe { encode_rows_with_bit_instructions(color_map, width, runs, maps) },
            SegmentLoop::Portable => encode_rows(color_map, width, runs, maps, list_set_bits),
        }
    }
}

/// [`encode_rows`] compiled for processors with BMI1, BMI2 and AVX2, whose bit instructions (`tzcnt`,
/// `bzhi`, `shrx`) and wide stores the segment loop is made of.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "bmi1,bmi2,avx2")]
unsafe fn encode_rows_with_bit_instructions(
    color_map: &[u8],
    width: usize,
    runs: &mut Vec<Run>,
    maps: &mut RowRunMaps,
) -> usize {
    encode_rows(color_map, width, runs, maps, list_set_bits)
}

/// As [`encode_rows_with_bit_instructions`], with AVX-512 as well, which lists each row's segment
/// starts by compressing 32 bits at a time.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "bmi1,bmi2,avx2,popcnt,avx512f,avx512bw,avx512vbmi2")]
unsafe fn encode_rows_with_avx512(color_map: &[u8], width: usize, runs: &mut Vec<Run>, maps: &mut RowRunMaps) -> usize {
    encode_rows(color_map, width, runs, maps, |words, pixels| list_set_bits_avx512(words, pixels))
}

/// Encodes and joins every row, given the masks.
#[inline(always)]
fn encode_rows(
    color_map: &[u8],
    width: usize,
    runs: &mut Vec<Run>,
    maps: &mut RowRunMaps,
    list_starts: impl Fn(&[u64], &mut [u16]) -> usize,
) -> usize {
    // Only the scalar loop keeps per-pixel maps and lists starts here.
    maps.maps.resize(2 * map_stride(width), 0);
    maps.segment_starts.resize(width + 1 + LISTING_SLACK, 0);
    let mut count = 0;
    for (y, row) in color_map.chunks_exact(width).enumerate() {
        if runs.len() < count + width {
            runs.resize((count + width).max(2 * runs.len()), Run::default());
        }
        let masks = &maps.masks;
        let (even_rows, odd_rows) = maps.maps.split_at_mut(map_stride(width));
        let (even_rows, odd_rows) = (&mut even_rows[..width + FILL_SPAN], &mut odd_rows[..width + FILL_SPAN]);
        let (map_above, map) = if y % 2 == 0 { (&*odd_rows, even_rows) } else { (&*even_rows, odd_rows) };
        let mut encoder = RowEncoder { row, y: y as u16, same_as_above: masks.same_as_above(y), map_above, map };
        let segment_starts = &mut maps.segment_starts[..];
        let row_starts = masks.starts(y);
        // The row's words without its zero word.
        let segment_count = list_starts(&row_starts[..row_starts.len() - 1], segment_starts);
        segment_starts[segment_count] = width as u16;
        let segment_starts = &segment_starts[..segment_count + 1];
        for pair in segment_starts[..segment_count].windows(2) {
            count += encoder.encode(runs, pair[0] as usize, pair[1] as usize, count);
        }
        // The row's last segment is kept whatever its colour.
        encoder.encode(runs, segment_starts[segment_count - 1] as usize, width, count);
        count += 1;
    }
    count
}

/// One row being encoded.
struct RowEncoder<'a> {
    row: &'a [u8],
    y: u16,
    /// The row's same-as-above bits (all clear on the first row).
    same_as_above: &'a [u64],
    /// The parent given to the run of each pixel of the row above.
    map_above: &'a [u32],
    /// The parent given to the run of each pixel of this row, being filled.
    map: &'a mut [u32],
}

impl RowEncoder<'_> {
    /// Writes the segment `[start, end)` as run `index`, joined to the row above, and returns 1 when it
    /// is kept (it is not background), else 0 (the next segment overwrites it; the row's last segment
    /// is kept by the caller).
    ///
    /// Needs `start < end <= row.len()`, `index < runs.len()`, maps of `row.len() + FILL_SPAN`
    /// entries holding parents (run indices below `index`) where the row above matches, and the row's
    /// same-as-above words with their zero word; `encode_rows` keeps to this, and the indexing
    /// below relies on it.
    #[inline(always)]
    fn encode(&mut self, runs: &mut [Run], start: usize, end: usize, index: usize) -> usize {
        debug_assert!(start < end && end <= self.row.len() && index < runs.len());
        debug_assert!(self.map.len() == self.row.len() + FILL_SPAN && self.map_above.len() == self.map.len());
        debug_assert!(self.same_as_above.len() == self.row.len().div_ceil(64) + 1);
        // SAFETY: `start < row.len()`.
        let color = unsafe { *self.row.get_unchecked(start) };
        let own = index as u32;
        let parent = self.parent_from_row_above(runs, start, end, own);
        fill_map(self.map, start, end, parent);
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
        // SAFETY: `first < end <= row.len() < map_above.len()`.
        let first_parent = unsafe { *self.map_above.get_unchecked(first) };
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
            let above_parent = self.map_above[start + later_stretch_starts.trailing_zeros() as usize];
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
            let above_parent = self.map_above[x];
            if parent == own {
                parent = above_parent;
            } else if parent != above_parent {
                parent = union(runs, parent, above_parent);
            }
        });
        parent
    }
}

/// Maps every pixel of the segment `[start, end)`, stored or not, to `parent`, its run's parent (a
/// background segment's map entries are never read). `map` has `FILL_SPAN` entries past the row end.
#[inline(always)]
fn fill_map(map: &mut [u32], start: usize, end: usize, parent: u32) {
    debug_assert!(start + FILL_SPAN <= map.len());
    // SAFETY: `start` is a pixel of the row and the map has `FILL_SPAN` entries past the row end.
    unsafe { map.get_unchecked_mut(start..start + FILL_SPAN) }.copy_from_slice(&[parent; FILL_SPAN]);
    if end - start > FILL_SPAN {
        map[start + FILL_SPAN..end].fill(parent);
    }
}

/// Joins the trees holding runs `a` and `b`; the smaller root becomes the parent of the larger, which
/// keeps every parent index below its child's.
pub(crate) fn union(runs: &mut [Run], a: u32, b: u32) -> u32 {
    let (root_a, root_b) = (find_root(runs, a), find_root(runs, b));
    let (root, child) = if root_a < root_b { (root_a, root_b) } else { (root_b, root_a) };
    runs[child as usize].parent = root;
    root
}

/// The root of `index`'s tree, halving the path on the way (each visited run skips to its grandparent).
fn find_root(runs: &mut [Run], mut index: u32) -> u32 {
    loop {
        let parent = runs[index as usize].parent;
        if parent == index {
            return index;
        }
        let grandparent = runs[parent as usize].parent;
        runs[index as usize].parent = grandparent;
        index = grandparent;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn encode(color_map: &[u8], width: usize) -> Vec<(u16, u16, u16, u8, u32)> {
        let mut runs = Vec::new();
        let count =
            encode_and_connect(color_map, width, color_map.len() / width, &mut runs, &mut RowRunMaps::default());
        runs[..count].iter().map(|run| (run.x, run.y, run.width, run.color, run.parent)).collect()
    }

    fn parents(color_map: &[u8], width: usize) -> Vec<u32> {
        encode(color_map, width).iter().map(|run| run.4).collect()
    }

    #[test]
    fn background_runs_are_dropped_except_at_the_end_of_a_row() {
        let color_map = [0, 3, 3, 0, 0, /**/ 0, 0, 0, 0, 0, /**/ 2, 2, 0, 0, 1];
        let expected = [(1, 0, 2, 3, 0), (3, 0, 2, 0, 1), (0, 1, 5, 0, 2), (0, 2, 2, 2, 3), (4, 2, 1, 1, 4)];
        assert_eq!(encode(&color_map, 5), expected);
    }

    #[test]
    fn long_runs_are_filled_past_the_fixed_span() {
        let mut color_map = vec![5u8; 2 * 37];
        color_map[20] = 6;
        let runs = encode(&color_map, 37);
        assert_eq!(runs[..3], [(0, 0, 20, 5, 0), (20, 0, 1, 6, 1), (21, 0, 16, 5, 0)]);
        assert_eq!(runs[3], (0, 1, 37, 5, 0));
    }

    #[test]
    fn every_build_of_the_segment_loop_encodes_alike() {
        let mut next_byte = crate::test_bytes::byte_source(0x853c_49e6_748f_ea9b);
        let mut noise = |palette: &[u8], pixels: usize| -> Vec<u8> {
            (0..pixels).map(|_| palette[next_byte() as usize % palette.len()]).collect()
        };
        // A comb row (a segment per pixel) above rows of three-pixel segments, each touching two
        // runs above, sixteen of them reaching past 32 runs above; then long segments under the
        // comb, joined stretch by stretch.
        let comb_rows = |width: usize| -> Vec<u8> {
            let comb = (0..width).map(|x| [1, 2][x % 2]);
            let threes = (0..width).map(|x| [1, 1, 1, 0][x % 4]);
            let long = (0..width).map(|x| if x % 100 < 90 { 1 } else { 3 });
            comb.clone().chain(threes).chain(comb.clone()).chain(long).collect()
        };
        // Segments of 33 to 64 pixels, wider than the vector window: under the comb (many runs
        // above), and under a row that matches only past their first 32 pixels, in two stretches
        // (the second the segment's last pixel).
        let window_rows = |width: usize| -> Vec<u8> {
            let comb = (0..width).map(|x| [1, 2][x % 2]);
            let fifties = (0..width).map(|x| if x % 56 < 50 { 1 } else { 3 });
            let late_match = (0..width).map(|x| if (34..40).contains(&(x % 64)) || x % 64 == 44 { 1 } else { 2 });
            let forties = (0..width).map(|x| if x % 64 < 45 { 1 } else { 3 });
            // Segments of exactly the window's 32 pixels, whose last pixel is a stretch of its own.
            let ends_match = (0..width).map(|x| if x % 40 < 6 || x % 40 == 31 { 1 } else { 2 });
            let thirty_twos = (0..width).map(|x| if x % 40 < 32 { 1 } else { 3 });
            comb.chain(fifties).chain(late_match).chain(forties).chain(ends_match).chain(thirty_twos).collect()
        };
        let maps = [
            // Mostly one colour, some noise, some background.
            (150, noise(&[1, 1, 1, 2, 0, 3], 150 * 40)),
            (150, comb_rows(150)),
            (200, window_rows(200)),
            (640, noise(&[1, 1, 2, 3, 0], 640 * 6)),
            (960, [comb_rows(960), noise(&[1, 2], 960 * 2)].concat()),
            // Wider than the vector loop takes.
            (1000, noise(&[1, 1, 2, 0], 1000 * 3)),
            (200, noise(&[1, 2, 3], 200 * 4)),
            (5, noise(&[1, 2], 5 * 7)),
            // The widest rows whose segment starts the vector loop lists as bytes (a segment per
            // pixel, and the width after the last start), and the narrowest that take 16 bits.
            (255, [comb_rows(255), window_rows(255), noise(&[1, 2, 0], 255 * 4)].concat()),
            (256, [comb_rows(256), window_rows(256), noise(&[1, 2, 0], 256 * 4)].concat()),
        ];
        // Each build reuses its buffers from map to map, as from frame to frame, wide to narrow.
        let builds: Vec<SegmentLoop> = SegmentLoop::ALL.iter().copied().filter(|build| build.is_supported()).collect();
        let mut buffers = vec![(Vec::new(), RowRunMaps::default()); builds.len()];
        for (width, color_map) in maps {
            let height = color_map.len() / width;
            let mut portable = Vec::new();
            let count = SegmentLoop::Portable.encode_and_join(
                &color_map,
                width,
                height,
                &mut portable,
                &mut RowRunMaps::default(),
                MaskSource::ColorMap,
            );
            portable.truncate(count);
            assert!(portable.len() > height);
            for (&build, (runs, maps)) in builds.iter().zip(&mut buffers) {
                let count = build.encode_and_join(&color_map, width, height, runs, maps, MaskSource::ColorMap);
                assert_eq!(runs[..count], portable[..], "{build:?} at width {width}");
            }
        }
    }

    #[test]
    fn a_u_shape_joins_at_its_base() {
        assert_eq!(parents(&[1, 0, 1, /**/ 1, 1, 1], 3), [0, 0, 0]);
    }

    #[test]
    fn diagonal_neighbours_and_other_colours_stay_apart() {
        // runs: 0 (1), 1 (2 at x2, row end), 2 (1 at x1), 3 (2 at x2)
        assert_eq!(parents(&[1, 0, 2, /**/ 0, 1, 2], 3), [0, 1, 2, 1]);
    }

    #[test]
    fn an_m_shape_merges_three_arms_through_two_unions() {
        let color_map = [1, 0, 1, 0, 1, /**/ 1, 0, 1, 0, 1, /**/ 1, 1, 1, 1, 1];
        assert_eq!(parents(&color_map, 5), [0; 7]);
    }
}
