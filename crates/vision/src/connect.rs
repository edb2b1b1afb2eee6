//! Run-length encoding with connected components: each row of the colour map becomes runs, and
//! each new run is joined to the overlapping same-colour runs of the row above (4-connectivity) by
//! a tree union-find kept in place in the runs' `parent` fields; a last pass points every run at
//! its region's root.
//!
//! Real frames change colour every few pixels, and a mispredicted branch costs about as much as a
//! segment's work, so the common path avoids branches on pixel data where it can: every segment is
//! written and only the count of stored runs decides whether it stays, and the first run above is
//! taken by a mask rather than a branch.

use crate::{NO_RUN, Run};

/// Map entries written at once for a segment; longer segments fill the rest separately.
const FILL_SPAN: usize = 8;

/// Scratch space reused from frame to frame: per-pixel maps of the row above and the current row
/// (for each column, the index of the first stored run of that row ending after it).
#[derive(Debug, Clone, Default)]
pub struct RowRunMaps {
    above: Vec<u32>,
    current: Vec<u32>,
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
    assert_eq!(color_map.len(), width * height, "colour map size must match width x height");
    for map in [&mut maps.above, &mut maps.current] {
        map.resize(width + FILL_SPAN, 0);
    }
    let mut count = 0;
    for (y, row) in color_map.chunks_exact(width).enumerate() {
        if runs.len() < count + width {
            runs.resize((count + width).max(2 * runs.len()), Run::default());
        }
        let mut start = 0;
        while start < width {
            let color = row[start];
            let end = run_end(row, start, color);
            let index = count as u32;
            fill_map(&mut maps.current, start, end, index);
            runs[count] =
                Run { x: start as u16, y: y as u16, width: (end - start) as u16, color, parent: index, next: NO_RUN };
            if y > 0 && color != 0 {
                let row_above = &color_map[(y - 1) * width..];
                join_with_row_above(runs, count, row_above, &maps.above);
            }
            count += usize::from(color != 0 || end == width);
            start = end;
        }
        std::mem::swap(&mut maps.above, &mut maps.current);
    }
    for index in 0..count {
        let parent = runs[index].parent as usize;
        runs[index].parent = runs[parent].parent;
    }
    count
}

/// One past the last pixel of the run of `color` starting at `start`; compares eight pixels at a time.
#[inline(always)]
fn run_end(row: &[u8], start: usize, color: u8) -> usize {
    let repeated = u64::from_ne_bytes([color; 8]);
    let mut x = start + 1;
    while let Some(chunk) = row.get(x..x + 8) {
        let differing = u64::from_le_bytes(chunk.try_into().expect("eight bytes")) ^ repeated;
        if differing != 0 {
            return x + (differing.trailing_zeros() / 8) as usize;
        }
        x += 8;
    }
    while x < row.len() && row[x] == color {
        x += 1;
    }
    x
}

/// Maps every pixel of the segment `[start, end)`, stored or not, to `index`: the next stored run.
#[inline(always)]
fn fill_map(map: &mut [u32], start: usize, end: usize, index: u32) {
    map[start..start + FILL_SPAN].copy_from_slice(&[index; FILL_SPAN]);
    if end - start > FILL_SPAN {
        map[start + FILL_SPAN..end].fill(index);
    }
}

/// Joins run `index` with the runs of the row above that overlap it and have its colour.
///
/// Each same-colour stretch of pixels above the run is one run above, found through `map_above`
/// at the stretch's first overlapping pixel. Stretches are found eight pixels at a time by comparing
/// bytes of `row_above` (the colour map from the row above on). The first stretch is taken without a
/// data-dependent branch; further stretches (a run bridging two runs above) are unions.
#[inline(always)]
fn join_with_row_above(runs: &mut [Run], index: usize, row_above: &[u8], map_above: &[u32]) {
    let run = runs[index];
    let own = index as u32;
    let (start, width) = (run.x as usize, run.width as usize);
    let mut stretch_starts = same_colour_stretch_starts(row_above, start, width.min(8), run.color, false);
    let first = start + (stretch_starts.trailing_zeros() / 8) as usize;
    let first_above_parent = runs[(map_above[first] as usize).min(index)].parent;
    // `parent = if stretch_starts != 0 { first_above_parent } else { own }`, without a branch.
    let take_mask = 0u32.wrapping_sub(u32::from(stretch_starts != 0));
    let mut parent = own ^ ((own ^ first_above_parent) & take_mask);
    stretch_starts &= stretch_starts.wrapping_sub(1);
    let mut offset = 0;
    loop {
        while stretch_starts != 0 {
            let above = map_above[start + offset + (stretch_starts.trailing_zeros() / 8) as usize] as usize;
            let above_parent = runs[above].parent;
            if parent == own {
                parent = above_parent;
            } else if parent != above_parent {
                parent = union(runs, parent, above_parent);
                runs[above].parent = parent;
            }
            stretch_starts &= stretch_starts - 1;
        }
        offset += 8;
        if offset >= width {
            break;
        }
        let previous_matches = row_above[start + offset - 1] == run.color;
        stretch_starts =
            same_colour_stretch_starts(row_above, start + offset, (width - offset).min(8), run.color, previous_matches);
    }
    runs[index].parent = parent;
}

/// Marks (with 0x80 in the byte) each pixel among the `count <= 8` from `start` of `row` that has
/// `color` while its left neighbour does not (`left_matches` tells for the first one).
#[inline(always)]
fn same_colour_stretch_starts(row: &[u8], start: usize, count: usize, color: u8, left_matches: bool) -> u64 {
    const HIGH_BITS: u64 = 0x8080_8080_8080_8080;
    const LOW_SEVEN: u64 = 0x7f7f_7f7f_7f7f_7f7f;
    let word = load_eight(row, start) ^ u64::from_ne_bytes([color; 8]);
    // A byte's high bit is set exactly when the byte is non-zero.
    let nonzero = (((word & LOW_SEVEN) + LOW_SEVEN) | word) & HIGH_BITS;
    let in_range = HIGH_BITS >> (8 * (8 - count));
    let matches = !nonzero & in_range;
    matches & !((matches << 8) | if left_matches { 0x80 } else { 0 })
}

/// Eight bytes of `bytes` from `start`, little-endian, zero past the end.
#[inline(always)]
fn load_eight(bytes: &[u8], start: usize) -> u64 {
    match bytes.get(start..start + 8) {
        Some(chunk) => u64::from_le_bytes(chunk.try_into().expect("eight bytes")),
        None => {
            let mut padded = [0u8; 8];
            let available = &bytes[start.min(bytes.len())..];
            padded[..available.len().min(8)].copy_from_slice(&available[..available.len().min(8)]);
            u64::from_le_bytes(padded)
        }
    }
}

/// Joins the trees holding runs `a` and `b`; the smaller root becomes the parent of the larger, which
/// keeps every parent index below its child's.
fn union(runs: &mut [Run], a: u32, b: u32) -> u32 {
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
