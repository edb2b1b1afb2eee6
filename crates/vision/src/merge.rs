//! Region merging: same-colour regions whose union fills enough of its bounding box become one.

use crate::color_lists::{RegionId, sort_largest_first};
use crate::region::join_run_chains;
use crate::{Region, Run};

/// True when `a` and `b` together cover more than `density` of the box that bounds them both.
pub fn passes_density_test(a: &Region, b: &Region, density: f64) -> bool {
    (a.area + b.area) as f64 > density * a.combined_box_area(b) as f64
}

/// Scratch space of [`merge_regions`], reused from call to call.
#[derive(Debug, Clone, Default)]
pub struct MergeScratch {
    /// Each region's left edge, then its top row, then its id, in increasing order, so that the
    /// search and most refusals read no region.
    by_left_edge: Vec<u64>,
    /// For each column up to the largest left edge and one more, the first entry of
    /// `by_left_edge` whose left edge is at or right of it.
    first_from_column: Vec<u32>,
}

/// Merges the regions of one colour's list (largest first) until no pair passes the density test,
/// and returns how many regions were absorbed. Each pass offers every region, largest first, the
/// regions after it in the list that lie close enough to pass at all (found from a table of the
/// regions by left edge, so that a frame of many small regions is not a quadratic cost); a merged
/// region keeps growing in the same pass. Absorbed regions leave the list, which is then sorted
/// again.
pub fn merge_regions(
    list: &mut Vec<RegionId>,
    regions: &mut [Region],
    runs: &mut [Run],
    density: f64,
    scratch: &mut MergeScratch,
) -> usize {
    let mut merged_total = 0;
    loop {
        scratch.index(list, regions);
        let mut merged = 0;
        for &keeper in list.iter() {
            if regions[keeper as usize].area == 0 {
                continue;
            }
            merged += absorb_neighbours(keeper, regions, runs, density, scratch);
        }
        if merged == 0 {
            return merged_total;
        }
        merged_total += merged;
        list.retain(|&id| regions[id as usize].area != 0);
        sort_largest_first(list, regions, &mut scratch.by_left_edge);
    }
}

impl MergeScratch {
    /// Indexes the regions of `list` by left edge.
    fn index(&mut self, list: &[RegionId], regions: &[Region]) {
        self.by_left_edge.clear();
        self.by_left_edge.extend(list.iter().map(|&id| {
            let region = &regions[id as usize];
            (u64::from(region.x1) << 48) | (u64::from(region.y1) << 32) | u64::from(id)
        }));
        self.by_left_edge.sort_unstable();
        self.first_from_column.clear();
        for (entry, &key) in self.by_left_edge.iter().enumerate() {
            let left = (key >> 48) as usize;
            while self.first_from_column.len() <= left {
                self.first_from_column.push(entry as u32);
            }
        }
        self.first_from_column.push(self.by_left_edge.len() as u32);
    }

    /// The entries of `by_left_edge` from the first whose left edge is at or right of `column`.
    fn entries_from_column(&self, column: i64) -> &[u64] {
        let last = self.first_from_column.len() - 1;
        let first = self.first_from_column[(column.max(0) as usize).min(last)];
        &self.by_left_edge[first as usize..]
    }
}

/// Offers `keeper` every later region of the pass (smaller, or as large with a higher id) whose
/// left edge allows the density test to pass, until none merges. Absorbed regions get area 0.
fn absorb_neighbours(
    keeper: RegionId,
    regions: &mut [Region],
    runs: &mut [Run],
    density: f64,
    scratch: &MergeScratch,
) -> usize {
    let kept = keeper as usize;
    let pass_area = regions[kept].area;
    let comes_later = |id: RegionId, area: u32| area < pass_area || (area == pass_area && id > keeper);
    let mut absorbed_count = 0;
    loop {
        let region = regions[kept];
        // Passing needs (A + a) > density * W * H with a <= pass_area, W >= the keeper's width and
        // H >= its height, so the union is at most `widest` pixels wide and `tallest` high.
        let longest = |across: u32| {
            // The quotient is positive, so truncating it is its floor.
            if density > 0.0 {
                ((region.area + pass_area) as f64 / (density * across as f64)) as i64 + 1
            } else {
                i64::MAX / 4
            }
        };
        let (widest, tallest) = (longest(region.box_height()), longest(region.box_width()));
        let (lowest_left, highest_left) = (region.x2 as i64 + 1 - widest, region.x1 as i64 + widest - 1);
        let (lowest_top, highest_top) = (region.y2 as i64 + 1 - tallest, region.y1 as i64 + tallest - 1);
        let mut grew = false;
        for &key in scratch.entries_from_column(lowest_left) {
            if (key >> 48) as i64 > highest_left {
                break;
            }
            let top = (key >> 32) as u16 as i64;
            if top < lowest_top || top > highest_top {
                continue;
            }
            let candidate = key as RegionId;
            let other = regions[candidate as usize];
            if other.area == 0 || candidate == keeper || !comes_later(candidate, other.area) {
                continue;
            }
            if passes_density_test(&regions[kept], &other, density) {
                regions[kept].absorb(&other);
                join_run_chains(&mut regions[kept], &other, runs);
                regions[candidate as usize].area = 0;
                absorbed_count += 1;
                grew = true;
            }
        }
        if !grew {
            return absorbed_count;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::NO_RUN;

    fn block(x: u16, y: u16, width: u16, rows: u16, first_run: u32) -> Region {
        let run = Run { x, y, width, color: 1, parent: first_run, next: NO_RUN };
        let mut region = Region::from_run(&run, first_run);
        for row in 1..rows {
            region.absorb(&Region::from_run(&Run { y: y + row, ..run }, first_run));
        }
        region
    }

    #[test]
    fn two_halves_of_a_split_block_merge_and_a_far_block_does_not() {
        let mut regions = [block(0, 0, 4, 4, 0), block(5, 0, 4, 4, 1), block(40, 40, 3, 3, 2)];
        let mut runs = [Run { next: NO_RUN, ..Run::default() }; 3];
        let mut list = vec![0, 1, 2];
        assert_eq!(merge_regions(&mut list, &mut regions, &mut runs, 0.75, &mut MergeScratch::default()), 1);
        assert_eq!(list, [0, 2]);
        let merged = regions[0];
        assert_eq!((merged.x1, merged.x2, merged.y2, merged.area), (0, 8, 3, 32));
        assert_eq!(merged.centroid(), ((4.0 * 6.0 + 4.0 * 26.0) / 32.0 + 0.5, 2.0));
        assert_eq!(runs[0].next, 1);
        assert_eq!(merged.last_run, 1);
    }

    #[test]
    fn a_pair_refused_early_merges_in_a_later_pass_once_the_keeper_has_grown() {
        let mut regions = [block(0, 0, 10, 10, 0), block(0, 11, 15, 3, 1), block(11, 0, 4, 10, 2)];
        let mut runs = [Run { next: NO_RUN, ..Run::default() }; 3];
        assert!(!passes_density_test(&regions[0], &regions[1], 0.8));
        assert!(passes_density_test(&regions[0], &regions[2], 0.8));
        let mut list = vec![0, 1, 2];
        assert_eq!(merge_regions(&mut list, &mut regions, &mut runs, 0.8, &mut MergeScratch::default()), 2);
        assert_eq!(list, [0]);
        assert_eq!((regions[0].area, regions[0].x2, regions[0].y2), (185, 14, 13));
        assert_eq!(regions[0].runs(&runs).count(), 3);
    }

    #[test]
    fn the_column_table_finds_candidates_far_right_and_none_past_the_last_left_edge() {
        // Two halves of a block near column 60000, a block at the left edge, and one whose search
        // starts right of every left edge.
        let mut regions =
            [block(60_000, 0, 4, 4, 0), block(60_005, 0, 4, 4, 1), block(0, 50, 3, 3, 2), block(65_000, 100, 2, 2, 3)];
        let mut runs = [Run { next: NO_RUN, ..Run::default() }; 4];
        let mut scratch = MergeScratch::default();
        let mut list = vec![0, 1, 2, 3];
        assert_eq!(merge_regions(&mut list, &mut regions, &mut runs, 0.75, &mut scratch), 1);
        assert_eq!(list, [0, 2, 3]);
        assert_eq!((regions[0].x1, regions[0].x2, regions[0].area), (60_000, 60_008, 32));
        // The table is reused: a smaller frame's regions after a wide one's.
        let mut small = [block(0, 0, 4, 4, 0), block(5, 0, 4, 4, 1)];
        assert_eq!(merge_regions(&mut vec![0, 1], &mut small, &mut runs, 0.75, &mut scratch), 1);
    }

    #[test]
    fn density_one_never_merges() {
        let mut regions = [block(0, 0, 2, 2, 0), block(2, 0, 2, 2, 1)];
        let mut runs = [Run { next: NO_RUN, ..Run::default() }; 2];
        assert_eq!(merge_regions(&mut vec![0, 1], &mut regions, &mut runs, 1.0, &mut MergeScratch::default()), 0);
    }
}
