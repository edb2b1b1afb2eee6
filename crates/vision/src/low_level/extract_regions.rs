//! Region extraction, the stage after the connection: each run added to its region's sums and
//! chain, every run pointed at its root, and the regions of at least their colour's least area
//! listed in the order of their roots. The portable extraction is here; at the AVX-512 level,
//! `x86::extract_regions_sums` adds sixteen runs at a time.

use crate::low_level::instruction_set::Kernels;
use crate::low_level::region::{MinAreas, Region, pixel_index_sums};
use crate::low_level::runs::{NO_RUN, Run};
use crate::low_level::union_find::root_in_order;
#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::{extract_regions_avx2, extract_regions_sums};

/// Scratch space of [`extract_regions`], reused from frame to frame.
#[derive(Debug, Clone, Default)]
pub struct RegionScratch {
    /// The portable extraction's totals and roots.
    portable: PortableScratch,
    /// The AVX2 extraction's records and roots.
    #[cfg(target_arch = "x86_64")]
    avx2: extract_regions_avx2::ExtractScratch,
    /// The AVX-512 extraction's records and lists.
    #[cfg(target_arch = "x86_64")]
    vectors: extract_regions_sums::SumsScratch,
}

/// Builds one region per connected component of non-background runs (after
/// [`encode_and_connect`](crate::encode_and_connect)), in order of their root runs, and chains each
/// region's runs (each run's `next` is the run of its region before it in row order, a root's and
/// a background run's [`NO_RUN`]). The runs' parents may also be trees whose parents come before
/// their children; they are pointed at their roots on the way (a parent after its run, or a
/// background run with a parent other than itself, may be a panic). The runs must lie within a
/// frame (no run ends past column 65535), as encoded runs do.
pub fn extract_regions(runs: &mut [Run], scratch: &mut RegionScratch, regions: &mut Vec<Region>) {
    extract_regions_of_least_area(runs, scratch, &[0; 256], regions);
}

/// As [`extract_regions`], keeping only the regions of at least `min_areas[color]` pixels, in the
/// same order (the others' runs are still pointed at their roots and chained).
pub fn extract_regions_of_least_area(
    runs: &mut [Run],
    scratch: &mut RegionScratch,
    min_areas: &MinAreas,
    regions: &mut Vec<Region>,
) {
    // Links from elsewhere (a merge joins chains at their roots) are not carried over.
    for (index, run) in runs.iter_mut().enumerate() {
        if run.parent as usize == index {
            run.next = NO_RUN;
        }
    }
    extract_encoded_regions(Kernels::process_default(), runs, scratch, min_areas, regions);
}

/// As [`extract_regions_of_least_area`], for runs whose roots' links are already [`NO_RUN`], as
/// the encoder leaves every run's (the vector extraction leaves the roots' links as they are).
pub(crate) fn extract_encoded_regions(
    kernels: Kernels,
    runs: &mut [Run],
    scratch: &mut RegionScratch,
    min_areas: &MinAreas,
    regions: &mut Vec<Region>,
) {
    match kernels {
        #[cfg(target_arch = "x86_64")]
        Kernels::Avx512(token) if runs.len() <= extract_regions_sums::MAX_VECTOR_RUNS => {
            extract_regions_sums::extract_with_vectors(token, runs, &mut scratch.vectors, min_areas, regions);
            return;
        }
        #[cfg(target_arch = "x86_64")]
        Kernels::Avx2(token) => {
            extract_regions_avx2::extract(token, runs, &mut scratch.avx2, min_areas, regions);
            return;
        }
        _ => {}
    }
    extract_regions_portably(runs, &mut scratch.portable, min_areas, regions);
}

/// A region's totals while its runs are added, kept at its root run's index: the root's record
/// is started over when the root is reached, so the records need no clearing between frames.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct RegionTotals {
    sum_x: u64,
    sum_y: u64,
    area: u32,
    /// The run added last (the head of the chain).
    first_run: u32,
    x1: u16,
    x2: u16,
    y1: u16,
    y2: u16,
}

impl RegionTotals {
    /// The totals of no runs, for a region whose root run is on row `y`.
    fn empty(y: u16) -> Self {
        RegionTotals { sum_x: 0, sum_y: 0, area: 0, first_run: NO_RUN, x1: u16::MAX, x2: 0, y1: y, y2: y }
    }
}

/// Scratch space of the portable extraction: the totals at each root's index, and the roots in
/// row order.
#[derive(Debug, Clone, Default)]
pub(crate) struct PortableScratch {
    totals: Vec<RegionTotals>,
    roots: Vec<u32>,
}

/// [`extract_regions_of_least_area`] on any processor. Each run adds itself to its root's totals
/// (a new root starting them without a branch: whether a run starts a region follows the frame's
/// noise, which no branch predicts), and only the regions that are large enough are then written.
pub(crate) fn extract_regions_portably(
    runs: &mut [Run],
    scratch: &mut PortableScratch,
    min_areas: &MinAreas,
    regions: &mut Vec<Region>,
) {
    regions.clear();
    if scratch.totals.len() < runs.len() {
        scratch.totals.resize(runs.len(), RegionTotals::default());
        scratch.roots.resize(runs.len(), 0);
    }
    let (totals, roots) = (&mut scratch.totals[..runs.len()], &mut scratch.roots[..runs.len()]);
    let mut root_count = 0;
    for index in 0..runs.len() {
        let Some(root) = root_in_order(runs, index) else { continue };
        let run = runs[index];
        // Only roots' records are read, so the run's own record can be started over whether or
        // not it is a root: a root then finds its record empty, without a branch or a select.
        totals[index] = RegionTotals::empty(run.y);
        let mut region = totals[root as usize];
        let (sum_x, sum_y) = pixel_index_sums(&run);
        region.sum_x += sum_x;
        region.sum_y += sum_y;
        region.area += u32::from(run.width);
        region.x1 = region.x1.min(run.x);
        region.x2 = region.x2.max(run.x + run.width - 1);
        region.y2 = run.y;
        runs[index].next = region.first_run;
        runs[index].parent = root;
        region.first_run = index as u32;
        totals[root as usize] = region;
        roots[root_count] = index as u32;
        root_count += usize::from(root == index as u32);
    }
    for &root in &roots[..root_count] {
        let totals = totals[root as usize];
        let color = runs[root as usize].color;
        if totals.area >= min_areas[usize::from(color)] {
            regions.push(Region {
                sum_x: totals.sum_x,
                sum_y: totals.sum_y,
                area: totals.area,
                first_run: totals.first_run,
                x1: totals.x1,
                x2: totals.x2,
                y2: totals.y2,
                y1: totals.y1,
                last_run: root,
                color,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::encode_and_connect::{RowRunMaps, encode_and_connect, encode_and_join};
    use crate::low_level::instruction_set::each_available_kernels;

    #[test]
    fn an_l_shape_has_its_box_area_centroid_and_runs() {
        let color_map = [7, 0, 0, /**/ 7, 7, 7];
        let mut runs = Vec::new();
        let count = encode_and_connect(&color_map, 3, 2, &mut runs, &mut RowRunMaps::default());
        runs.truncate(count);
        let (mut scratch, mut regions) = (RegionScratch::default(), Vec::new());
        extract_regions(&mut runs, &mut scratch, &mut regions);
        assert_eq!(regions.len(), 1);
        let region = regions[0];
        assert_eq!((region.x1, region.y1, region.x2, region.y2, region.area), (0, 0, 2, 1, 4));
        assert_eq!(region.centroid(), (0.75 + 0.5, 0.75 + 0.5));
        let widths: Vec<u16> = region.runs(&runs).map(|run| run.width).collect();
        assert_eq!(widths, [3, 1]);
    }

    #[test]
    fn links_left_from_elsewhere_do_not_survive_an_extraction() {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x2545_f491_4f6c_dd1d);
        let color_map: Vec<u8> = (0..60 * 20).map(|_| [1, 1, 2, 0][next_byte() as usize % 4]).collect();
        let mut runs = Vec::new();
        let count = encode_and_connect(&color_map, 60, 20, &mut runs, &mut RowRunMaps::default());
        runs.truncate(count);
        let (mut expected_runs, mut expected) = (runs.clone(), Vec::new());
        extract_regions_portably(&mut expected_runs, &mut Default::default(), &[0; 256], &mut expected);
        // As a merge leaves them: some roots' links name other runs.
        for (index, run) in runs.iter_mut().enumerate() {
            run.next = (index as u32 * 7 + 3) % count as u32;
        }
        let (mut scratch, mut regions) = (RegionScratch::default(), Vec::new());
        extract_regions(&mut runs, &mut scratch, &mut regions);
        assert_eq!((regions, runs), (expected, expected_runs));
    }

    #[test]
    fn every_instruction_set_extracts_as_the_portable_code_does() {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x510e_527f_ade6_82d1);
        let mut scratch = RegionScratch::default();
        // Trees as the union-find leaves them, noisy and blocky, with least areas that drop some.
        for (width, height, palette) in [(60, 20, &[1, 1, 2, 0][..]), (208, 160, &[1, 2, 3, 4, 0]), (7, 3, &[0, 5])] {
            let color_map: Vec<u8> =
                (0..width * height).map(|_| palette[next_byte() as usize % palette.len()]).collect();
            let mut runs = Vec::new();
            let count = encode_and_join(&color_map, width, height, &mut runs, &mut RowRunMaps::default());
            runs.truncate(count);
            let min_areas: MinAreas = std::array::from_fn(|color| (color % 3) as u32);
            let (mut expected_runs, mut expected) = (runs.clone(), Vec::new());
            extract_regions_portably(&mut expected_runs, &mut Default::default(), &min_areas, &mut expected);
            for kernels in each_available_kernels("region extraction") {
                let (mut found_runs, mut found) = (runs.clone(), Vec::new());
                extract_encoded_regions(kernels, &mut found_runs, &mut scratch, &min_areas, &mut found);
                let set = kernels.instruction_set();
                assert_eq!((found, found_runs), (expected.clone(), expected_runs.clone()), "{set}, {width}x{height}");
            }
        }
    }
}
