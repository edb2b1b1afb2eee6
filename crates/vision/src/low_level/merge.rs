//! Region merging, the last stage: same-colour regions whose union fills enough of its bounding
//! box become one (the passes are `merge_passes`; at the AVX-512 level they are compiled with its
//! filter, `x86::merge_passes_avx512`).

use crate::low_level::instruction_set::Kernels;
use crate::low_level::merge_passes::{CandidateFilter, merge_in_passes};
pub use crate::low_level::merge_passes::{MergeScratch, passes_density_test};
use crate::low_level::region::Region;
use crate::low_level::runs::Run;
use crate::low_level::sort::RegionId;
#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::merge_passes_avx512;

/// Merges the regions of one colour's list (largest first) until no pair passes the density test,
/// and returns how many regions were absorbed. Each pass offers every region, largest first, the
/// regions after it in the list (smaller, or as large with a higher id), largest first, again and
/// again while it grows; each is tested against the region as it has grown so far, and only those
/// whose left edge and top row lie close enough to pass at all are tested. Absorbed regions leave
/// the list, which is then sorted again.
pub fn merge_regions(
    list: &mut Vec<RegionId>,
    regions: &mut [Region],
    runs: &mut [Run],
    density: f64,
    scratch: &mut MergeScratch,
) -> usize {
    merge_regions_with(Kernels::process_default(), list, regions, runs, density, scratch)
}

/// As [`merge_regions`], with `kernels`.
pub(crate) fn merge_regions_with(
    kernels: Kernels,
    list: &mut Vec<RegionId>,
    regions: &mut [Region],
    runs: &mut [Run],
    density: f64,
    scratch: &mut MergeScratch,
) -> usize {
    // No pair to merge: nothing to lay out (on a real frame, two or three colours' lists).
    if list.len() < 2 {
        return 0;
    }
    match CandidateFilter::of(kernels) {
        #[cfg(target_arch = "x86_64")]
        CandidateFilter::Avx512(token) => {
            merge_passes_avx512::merge_in_passes(token, list, regions, runs, density, scratch)
        }
        CandidateFilter::Portable => merge_in_passes(list, regions, runs, density, scratch, CandidateFilter::Portable),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::instruction_set::each_available_kernels;
    use crate::low_level::merge_passes::FILTER_WIDTH;
    use crate::low_level::merge_reach::Reach;
    use crate::low_level::region::join_run_chains;
    use crate::low_level::runs::NO_RUN;
    use crate::low_level::sort::sort_largest_first;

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
    fn regions_far_right_merge_and_the_scratch_serves_a_smaller_list_next() {
        // Two halves of a block near column 60000, a block at the left edge, and one near the
        // last column, whose reach is cut at the edges' end.
        let mut regions =
            [block(60_000, 0, 4, 4, 0), block(60_005, 0, 4, 4, 1), block(0, 50, 3, 3, 2), block(65_000, 100, 2, 2, 3)];
        let mut runs = [Run { next: NO_RUN, ..Run::default() }; 4];
        let mut scratch = MergeScratch::default();
        let mut list = vec![0, 1, 2, 3];
        assert_eq!(merge_regions(&mut list, &mut regions, &mut runs, 0.75, &mut scratch), 1);
        assert_eq!(list, [0, 2, 3]);
        assert_eq!((regions[0].x1, regions[0].x2, regions[0].area), (60_000, 60_008, 32));
        // The scratch is reused: a smaller frame's regions after a wide one's.
        let mut small = [block(0, 0, 4, 4, 0), block(5, 0, 4, 4, 1)];
        assert_eq!(merge_regions(&mut vec![0, 1], &mut small, &mut runs, 0.75, &mut scratch), 1);
    }

    #[test]
    fn a_keeper_takes_the_larger_of_two_candidates_that_exclude_each_other() {
        // Each of `right` (12 pixels) and `below` (8) fills the keeper's box out exactly; all three
        // fill 36 of 42 pixels, under 0.9. The larger is offered first, though `below` lies
        // further left.
        let (keeper, right, below) = (block(0, 0, 4, 4, 0), block(4, 0, 3, 4, 1), block(0, 4, 4, 2, 2));
        let mut regions = [keeper, right, below];
        let mut runs = [Run { next: NO_RUN, ..Run::default() }; 3];
        assert!(passes_density_test(&keeper, &below, 0.9));
        let mut list = vec![0, 1, 2];
        assert_eq!(merge_regions(&mut list, &mut regions, &mut runs, 0.9, &mut MergeScratch::default()), 1);
        assert_eq!(list, [0, 2]);
        assert_eq!((regions[0].x2, regions[0].y2, regions[0].area), (6, 3, 28));
    }

    #[test]
    fn a_region_out_of_reach_never_passes_and_both_filters_agree() {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x2545_f491_4f6c_dd1d);
        // Regions from within 40 pixels of `origin`, ending by column and row 65534 (a run ends
        // within 16 bits).
        let mut random_region = |origin: u16| {
            let (x, y) = (origin + next_byte() as u16 % 40, origin + next_byte() as u16 % 40);
            let width = (next_byte() as u16 % 12).min(u16::MAX - 1 - x) + 1;
            let height = (next_byte() as u16 % 12).min(u16::MAX - 1 - y) + 1;
            let mut region = block(x, y, width, height, 0);
            region.area = 1 + (next_byte() as u32) % region.area;
            region
        };
        let filters: Vec<CandidateFilter> =
            each_available_kernels("candidate filters").into_iter().map(CandidateFilter::of).collect();
        let (mut passing, mut mixed_masks) = (0, 0);
        for round in 0..4000 {
            let (origin, density) = ([0, 100, 65_480, 65_495][round % 4], [0.0, 0.3, 0.75, 0.95][round / 4 % 4]);
            let keeper = random_region(origin);
            let others: [Region; FILTER_WIDTH] = std::array::from_fn(|_| random_region(origin));
            let largest_area = others.iter().map(|other| other.area).max().unwrap().max(keeper.area);
            let reach = Reach::of(&keeper, largest_area, density);
            for other in &others {
                if passes_density_test(&keeper, other, density) {
                    passing += 1;
                    let reach = reach.expect("a passing region is within reach");
                    assert!(other.x1.wrapping_sub(reach.lowest_left) <= reach.left_span, "{keeper:?} {other:?}");
                    assert!(other.y1.wrapping_sub(reach.lowest_top) <= reach.top_span, "{keeper:?} {other:?}");
                }
            }
            let Some(reach) = reach else { continue };
            let lefts = others.map(|other| other.x1);
            let tops = others.map(|other| other.y1);
            let masks: Vec<u32> = filters.iter().map(|filter| filter.within(&lefts, &tops, &reach)).collect();
            assert_eq!(masks[0], masks[1], "{reach:?}");
            mixed_masks += usize::from(masks[0] != 0 && masks[0] != u32::MAX);
        }
        assert!(passing > 1000 && mixed_masks > 1000, "{passing} passing pairs, {mixed_masks} mixed masks");
    }

    /// Merges as [`merge_regions`] describes, plainly: every later region of the list offered to
    /// each keeper, again and again while it grows, pass after pass.
    fn merge_plainly(list: &mut Vec<RegionId>, regions: &mut [Region], runs: &mut [Run], density: f64) -> usize {
        let mut merged_total = 0;
        loop {
            let mut merged = 0;
            for position in 0..list.len() {
                let kept = list[position] as usize;
                let mut grew = regions[kept].area != 0;
                while grew {
                    grew = false;
                    for &candidate in &list[position + 1..] {
                        let other = regions[candidate as usize];
                        if other.area != 0 && passes_density_test(&regions[kept], &other, density) {
                            regions[kept].absorb(&other);
                            join_run_chains(&mut regions[kept], &other, runs);
                            regions[candidate as usize].area = 0;
                            (merged, grew) = (merged + 1, true);
                        }
                    }
                }
            }
            if merged == 0 {
                return merged_total;
            }
            merged_total += merged;
            list.retain(|&id| regions[id as usize].area != 0);
            sort_largest_first(list, regions, &mut Vec::new());
        }
    }

    #[test]
    fn merging_merges_as_a_plain_merge_of_every_pair_does() {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x3c6e_f372_fe94_f82b);
        let (mut merging_lists, mut unmerged_lists) = (0, 0);
        for round in 0..600 {
            let count = 1 + next_byte() as usize % 90;
            let spread = [20, 60, 200][round % 3];
            let regions: Vec<Region> = (0..count as u32)
                .map(|id| {
                    let (x, y) = (next_byte() as u16 % spread, next_byte() as u16 % spread);
                    let mut region = block(x, y, next_byte() as u16 % 8 + 1, next_byte() as u16 % 8 + 1, id);
                    region.area = 1 + next_byte() as u32 % region.area;
                    region
                })
                .collect();
            let density = [0.2, 0.5, 0.75, 0.9][round / 3 % 4];
            let mut list: Vec<RegionId> = (0..count as RegionId).collect();
            sort_largest_first(&mut list, &regions, &mut Vec::new());
            let (mut expected, mut expected_list) = (regions.clone(), list.clone());
            let mut expected_runs = vec![Run { next: NO_RUN, ..Run::default() }; count];
            let mut runs = expected_runs.clone();
            let mut merged = regions.clone();
            let absorbed = merge_regions(&mut list, &mut merged, &mut runs, density, &mut MergeScratch::default());
            assert_eq!(absorbed, merge_plainly(&mut expected_list, &mut expected, &mut expected_runs, density));
            assert_eq!((list, merged, runs), (expected_list, expected, expected_runs), "round {round}");
            merging_lists += usize::from(absorbed > 0);
            unmerged_lists += usize::from(absorbed == 0 && count > 1);
        }
        assert!(merging_lists > 200 && unmerged_lists > 50, "{merging_lists} merging, {unmerged_lists} unmerged");
    }

    #[test]
    fn every_instruction_set_merges_as_the_portable_merge_does() {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x6a09_e667_f3bc_c909);
        let regions: Vec<Region> = (0..120)
            .map(|id| {
                let (x, y) = (next_byte() as u16 % 60, next_byte() as u16 % 60);
                block(x, y, next_byte() as u16 % 6 + 1, next_byte() as u16 % 6 + 1, id)
            })
            .collect();
        let mut list: Vec<RegionId> = (0..regions.len() as RegionId).collect();
        sort_largest_first(&mut list, &regions, &mut Vec::new());
        let runs = vec![Run { next: NO_RUN, ..Run::default() }; regions.len()];
        let (mut portable, mut portable_list, mut portable_runs) = (regions.clone(), list.clone(), runs.clone());
        let portable_merged = merge_in_passes(
            &mut portable_list,
            &mut portable,
            &mut portable_runs,
            0.6,
            &mut MergeScratch::default(),
            CandidateFilter::Portable,
        );
        assert!(portable_merged > 10, "{portable_merged} merged");
        for kernels in each_available_kernels("merging") {
            let (mut regions, mut list, mut runs) = (regions.clone(), list.clone(), runs.clone());
            let merged =
                merge_regions_with(kernels, &mut list, &mut regions, &mut runs, 0.6, &mut MergeScratch::default());
            assert_eq!(
                (merged, &list, &regions, &runs),
                (portable_merged, &portable_list, &portable, &portable_runs),
                "{:?}",
                kernels.instruction_set()
            );
        }
    }

    /// A region of the one-pixel runs at `pixels` (in row order), chained from run `first_run`.
    fn of_pixels(pixels: &[(u16, u16)], first_run: u32) -> Region {
        let run = |&(x, y): &(u16, u16)| Run { x, y, width: 1, color: 1, parent: first_run, next: NO_RUN };
        let mut region = Region::from_run(&run(&pixels[0]), first_run);
        for pixel in &pixels[1..] {
            region.absorb(&Region::from_run(&run(pixel), first_run));
        }
        region
    }

    #[test]
    fn a_keeper_is_offered_the_regions_its_growth_brings_within_reach_in_list_order() {
        // ...a.b..c
        // ..aa.b..c
        // ..a.bb..c
        // ...d.....
        let a = of_pixels(&[(3, 0), (2, 1), (3, 1), (2, 2)], 0);
        let b = of_pixels(&[(5, 0), (5, 1), (4, 2), (5, 2)], 1);
        let c = of_pixels(&[(8, 0), (8, 1), (8, 2)], 2);
        let d = of_pixels(&[(3, 3)], 3);
        let mut regions = [a, b, c, d];
        // At the pass's start `c` is out of `a`'s reach, `d` within it; once `a` has taken `b`,
        // `c` passes with it (11 of 21 pixels), and with `c` taken `d` no longer does (12 of 28).
        // Had `d` been offered first (9 of 16 with `a` and `b`), `c` would not pass afterwards.
        let reach = Reach::of(&a, a.area, 0.5).unwrap();
        assert!(c.x1.wrapping_sub(reach.lowest_left) > reach.left_span);
        assert!(d.x1.wrapping_sub(reach.lowest_left) <= reach.left_span);
        let mut runs = [Run { next: NO_RUN, ..Run::default() }; 4];
        let mut list = vec![0, 1, 2, 3];
        assert_eq!(merge_regions(&mut list, &mut regions, &mut runs, 0.5, &mut MergeScratch::default()), 2);
        assert_eq!(list, [0, 3]);
        assert_eq!((regions[0].area, regions[0].x1, regions[0].y1, regions[0].x2, regions[0].y2), (11, 2, 0, 8, 2));
        assert_eq!(regions[0].runs(&runs).count(), 3, "the chains of a, b and c");
    }

    #[test]
    fn lists_of_fewer_than_two_regions_merge_nothing() {
        let mut regions = [block(0, 0, 4, 4, 0), block(5, 0, 4, 4, 1)];
        let mut runs = [Run { next: NO_RUN, ..Run::default() }; 2];
        let mut scratch = MergeScratch::default();
        for mut list in [vec![], vec![1]] {
            let before = list.clone();
            assert_eq!(merge_regions(&mut list, &mut regions, &mut runs, 0.0, &mut scratch), 0);
            assert_eq!(list, before);
        }
        assert_eq!(regions[1].area, 16);
        // The same two as one list merge.
        assert_eq!(merge_regions(&mut vec![0, 1], &mut regions, &mut runs, 0.0, &mut scratch), 1);
    }

    #[test]
    fn density_one_never_merges() {
        let mut regions = [block(0, 0, 2, 2, 0), block(2, 0, 2, 2, 1)];
        let mut runs = [Run { next: NO_RUN, ..Run::default() }; 2];
        assert_eq!(merge_regions(&mut vec![0, 1], &mut regions, &mut runs, 1.0, &mut MergeScratch::default()), 0);
    }

    #[test]
    fn the_smallest_positive_density_merges_every_region_of_the_list() {
        // Far apart, at opposite corners of the widest frame: at so low a density any pair passes.
        let mut regions = [block(0, 0, 2, 2, 0), block(65_000, 65_000, 3, 3, 1), block(30_000, 100, 1, 1, 2)];
        let mut runs = [Run { next: NO_RUN, ..Run::default() }; 3];
        let mut list = vec![1, 0, 2];
        assert_eq!(merge_regions(&mut list, &mut regions, &mut runs, 1e-300, &mut MergeScratch::default()), 2);
        assert_eq!(list, [1]);
        assert_eq!(
            (regions[1].area, regions[1].x1, regions[1].y1, regions[1].x2, regions[1].y2),
            (14, 0, 0, 65_002, 65_002)
        );
    }
}
