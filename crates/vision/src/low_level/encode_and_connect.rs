//! Run-length encoding with connected components: each row of the colour map becomes runs, and
//! each new run is joined to the overlapping same-colour runs of the row above (4-connectivity) by
//! a tree union-find kept in place in the runs' `parent` fields; a last pass points every run at
//! its region's root (in the segmenter, region extraction does that on its own pass).
//!
//! Real frames change colour every few pixels, and a mispredicted branch costs about as much as a
//! segment's work, so the common path avoids branches on pixel data: the segment starts and the
//! pixels that match the pixel above are bit masks made for the whole frame at once, every segment
//! is written and only the count of stored runs decides whether it stays, and the parent from the
//! row above is chosen by a select rather than a branch (`segment_loop`). At the AVX-512 level, rows
//! up to 960 pixels are encoded sixteen segments at a time instead (`x86::encode_vectors`). This
//! file chooses the kernels; the scalar loop is the reference the others are tested against.

use crate::low_level::instruction_set::Kernels;
use crate::low_level::row_masks::list_set_bits;
use crate::low_level::runs::Run;
pub use crate::low_level::segment_loop::RowRunMaps;
use crate::low_level::segment_loop::encode_rows;
#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::{encode_scalar_loop, encode_segments_avx2, encode_vectors};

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
    encode_and_join_with(Kernels::process_default(), color_map, width, height, runs, maps, MaskSource::ColorMap)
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

/// As [`encode_and_join`], with `kernels` and the row masks from `masks`.
pub(crate) fn encode_and_join_with(
    kernels: Kernels,
    color_map: &[u8],
    width: usize,
    height: usize,
    runs: &mut Vec<Run>,
    maps: &mut RowRunMaps,
    masks: MaskSource,
) -> usize {
    assert_eq!(color_map.len(), width * height, "colour map size must match width x height");
    if color_map.is_empty() {
        return 0;
    }
    match masks {
        MaskSource::ColorMap => maps.masks.compute(kernels, color_map, width, height),
        MaskSource::FlatMarks => maps.flat_marks.fill_rows(kernels, width, height, &mut maps.masks),
    }
    match kernels {
        #[cfg(target_arch = "x86_64")]
        Kernels::Avx512(token) if width <= encode_vectors::MAX_VECTOR_WIDTH => {
            encode_vectors::encode_rows_with_vectors(token, color_map, width, runs, &maps.masks, &mut maps.vector_rows)
        }
        #[cfg(target_arch = "x86_64")]
        Kernels::Avx512(token) => encode_scalar_loop::encode_rows_avx512(token, color_map, width, runs, maps),
        #[cfg(target_arch = "x86_64")]
        Kernels::Avx2(token) if width <= encode_segments_avx2::MAX_WIDTH => {
            let RowRunMaps { masks, segment_parents, segment_steps, .. } = maps;
            encode_segments_avx2::encode_rows(token, color_map, width, runs, masks, segment_parents, segment_steps)
        }
        #[cfg(target_arch = "x86_64")]
        Kernels::Avx2(token) => encode_scalar_loop::encode_rows_avx2(token, color_map, width, runs, maps),
        Kernels::Portable => {
            let RowRunMaps { masks, segment_starts, pixel_maps, .. } = maps;
            encode_rows(color_map, width, runs, masks, segment_starts, pixel_maps, list_set_bits)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::instruction_set::each_available_kernels;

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
    fn every_instruction_set_encodes_alike() {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x853c_49e6_748f_ea9b);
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
            // The widest rows the AVX2 vector loop takes (a segment's window reaching the last
            // half of the row's words), the narrowest it leaves to the scalar loop, and the AIBO's.
            (224, [comb_rows(224), window_rows(224), noise(&[1, 2, 0], 224 * 4)].concat()),
            (225, [comb_rows(225), window_rows(225), noise(&[1, 2, 0], 225 * 4)].concat()),
            (208, [window_rows(208), noise(&[1, 1, 2, 3, 0], 208 * 8)].concat()),
            (176, [noise(&[1, 2, 0], 176 * 4), comb_rows(176)].concat()),
            // The widest rows whose segment starts the AVX-512 vector loop lists as bytes (a segment per
            // pixel, and the width after the last start), and the narrowest that take 16 bits.
            (255, [comb_rows(255), window_rows(255), noise(&[1, 2, 0], 255 * 4)].concat()),
            (256, [comb_rows(256), window_rows(256), noise(&[1, 2, 0], 256 * 4)].concat()),
        ];
        // Each build reuses its buffers from map to map, as from frame to frame, wide to narrow.
        let builds = each_available_kernels("segment loop builds");
        let mut buffers = vec![(Vec::new(), RowRunMaps::default()); builds.len()];
        for (width, color_map) in maps {
            let height = color_map.len() / width;
            let mut portable = Vec::new();
            let count = encode_and_join_with(
                Kernels::Portable,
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
                let count = encode_and_join_with(build, &color_map, width, height, runs, maps, MaskSource::ColorMap);
                assert_eq!(runs[..count], portable[..], "{:?} at width {width}", build.instruction_set());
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
