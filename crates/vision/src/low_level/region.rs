//! A region: a connected component of runs, with its box, area, centroid and chain of runs.

use crate::low_level::runs::Run;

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
pub(crate) fn pixel_index_sums(run: &Run) -> (u64, u64) {
    let width = run.width as u64;
    (width * run.x as u64 + width * (width - 1) / 2, width * run.y as u64)
}

/// Appends `tail`'s chain of runs to `head`'s.
pub fn join_run_chains(head: &mut Region, tail: &Region, runs: &mut [Run]) {
    runs[head.last_run as usize].next = tail.first_run;
    head.last_run = tail.last_run;
}

/// The least area of a region that [`extract_regions_of_least_area`] keeps, by colour-class index.
pub type MinAreas = [u32; 256];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::runs::NO_RUN;

    #[test]
    fn a_lone_pixel_at_the_origin_has_its_centroid_at_the_pixel_centre() {
        let region = Region::from_run(&Run { x: 0, y: 0, width: 1, color: 1, parent: 0, next: NO_RUN }, 0);
        assert_eq!(region.centroid(), (0.5, 0.5));
        assert_eq!(region.combined_box_area(&region), 1);
    }
}
