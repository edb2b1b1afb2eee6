//! Regions: the connected components of runs, with box, area, centroid and their chain of runs.

use crate::{NO_RUN, Run};

/// A connected region of one colour. Boxes are inclusive pixel indices; the pixel sums give an
/// exact centroid, also after merging. The layout is fixed (the vector extraction writes the
/// first 32 bytes as one vector).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Region {
    /// Sum of the column indices of its pixels.
    pub sum_x: u64,
    /// Sum of the row indices of its pixels.
    pub sum_y: u64,
    /// Number of pixels.
    pub area: u32,
    /// First run of its chain (follow `Run::next`): the run added last, so the chain runs from
    /// the region's bottom row up to its root.
    pub first_run: u32,
    /// Leftmost column.
    pub x1: u16,
    /// Rightmost column.
    pub x2: u16,
    /// Bottom row.
    pub y2: u16,
    /// Top row.
    pub y1: u16,
    /// Last run of its chain: the root, the region's first run in row order (after merging, the
    /// root of the last region absorbed).
    pub last_run: u32,
    /// Colour-class index.
    pub color: u8,
}

impl Region {
    /// A region made of a single run.
    pub fn from_run(run: &Run, run_index: u32) -> Self {
        let (sum_x, sum_y) = pixel_index_sums(run);
        Region {
            color: run.color,
            x1: run.x,
            y1: run.y,
            x2: run.x + run.width - 1,
            y2: run.y,
            area: run.width as u32,
            sum_x,
            sum_y,
            first_run: run_index,
            last_run: run_index,
        }
    }

    /// Centroid in image coordinates (a pixel's centre is at index + 0.5).
    pub fn centroid(&self) -> (f64, f64) {
        let area = self.area as f64;
        (self.sum_x as f64 / area + 0.5, self.sum_y as f64 / area + 0.5)
    }

    /// Box width in pixels.
    pub fn box_width(&self) -> u32 {
        (self.x2 - self.x1) as u32 + 1
    }

    /// Box height in pixels.
    pub fn box_height(&self) -> u32 {
        (self.y2 - self.y1) as u32 + 1
    }

    /// Adds the pixels of `other` (a disjoint region of the same colour) to this region's box, area and
    /// sums; the run chains are joined separately by [`join_run_chains`].
    pub fn absorb(&mut self, other: &Region) {
        self.x1 = self.x1.min(other.x1);
        self.y1 = self.y1.min(other.y1);
        self.x2 = self.x2.max(other.x2);
        self.y2 = self.y2.max(other.y2);
        self.area += other.area;
        self.sum_x += other.sum_x;
        self.sum_y += other.sum_y;
    }

    /// The area of the box bounding both regions, in pixels.
    pub fn combined_box_area(&self, other: &Region) -> u64 {
        let width = self.x2.max(other.x2) - self.x1.min(other.x1);
        let height = self.y2.max(other.y2) - self.y1.min(other.y1);
        (width as u64 + 1) * (height as u64 + 1)
    }

    /// The runs of this region, following the chain from `first_run`: the runs of each region it
    /// was built from in reverse row order (right to left within a row).
    pub fn runs<'a>(&self, runs: &'a [Run]) -> impl Iterator<Item = &'a Run> + 'a {
        let mut next = self.first_run;
        std::iter::from_fn(move || {
            let run = runs.get(next as usize)?;
            next = run.next;
            Some(run)
        })
    }
}

/// The sums of the column and of the row indices of a run's pixels.
#[inline]
fn pixel_index_sums(run: &Run) -> (u64, u64) {
    let width = run.width as u64;
    (width * run.x as u64 + width * (width - 1) / 2, width * run.y as u64)
}

/// Appends `tail`'s chain of runs to `head`'s.
pub fn join_run_chains(head: &mut Region, tail: &Region, runs: &mut [Run]) {
    runs[head.last_run as usize].next = tail.first_run;
    head.last_run = tail.last_run;
}

/// Scratch space of [`extract_regions`], reused from frame to frame.
#[derive(Debug, Clone, Default)]
pub struct RegionScratch {
    /// The portable extraction's totals and roots.
    portable: PortableScratch,
    #[cfg(target_arch = "x86_64")]
    vectors: crate::region_sums::SumsScratch,
}

/// Builds one region per connected component of non-background runs (after
/// [`encode_and_connect`](crate::encode_and_connect)), in order of their root runs, and chains each
/// region's runs (each run's `next` is the run of its region before it in row order, a root's and
/// a background run's [`NO_RUN`]). The runs' parents may also be trees whose parents come before
/// their children; they are pointed at their roots on the way (a parent after its run, or a
/// background run with a parent other than itself, may be a panic). The runs must lie within a
/// frame (no run ends past column 65535), as encoded runs do. Uses AVX-512 where the processor has
/// it.
pub fn extract_regions(runs: &mut [Run], scratch: &mut RegionScratch, regions: &mut Vec<Region>) {
    extract_regions_of_least_area(runs, scratch, &[0; 256], regions);
}

/// The least area of a region that [`extract_regions_of_least_area`] keeps, by colour-class index.
pub type MinAreas = [u32; 256];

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
    extract_encoded_regions(runs, scratch, min_areas, regions);
}

/// As [`extract_regions_of_least_area`], for runs whose roots' links are already [`NO_RUN`], as
/// the encoder leaves every run's (the vector extraction leaves the roots' links as they are).
pub(crate) fn extract_encoded_regions(
    runs: &mut [Run],
    scratch: &mut RegionScratch,
    min_areas: &MinAreas,
    regions: &mut Vec<Region>,
) {
    #[cfg(target_arch = "x86_64")]
    if crate::region_sums::vectors_available() && runs.len() <= crate::region_sums::MAX_VECTOR_RUNS {
        crate::region_sums::extract_with_vectors(runs, &mut scratch.vectors, min_areas, regions);
        return;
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
        let run = runs[index];
        if run.color == 0 {
            // A background run is in no chain.
            runs[index].next = NO_RUN;
            continue;
        }
        // The parent comes earlier (or is the run itself), and an earlier run's parent is already its
        // root: the root is one load away.
        let root = runs[run.parent as usize].parent;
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
    use crate::{RowRunMaps, encode_and_connect};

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
        let mut next_byte = crate::test_bytes::byte_source(0x2545_f491_4f6c_dd1d);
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
    fn a_lone_pixel_at_the_origin_has_its_centroid_at_the_pixel_centre() {
        let region = Region::from_run(&Run { x: 0, y: 0, width: 1, color: 1, parent: 0, next: NO_RUN }, 0);
        assert_eq!(region.centroid(), (0.5, 0.5));
        assert_eq!(region.combined_box_area(&region), 1);
    }
}
