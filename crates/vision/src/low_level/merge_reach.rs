//! A keeper's reach in merging: where a region's left edge and top row must lie to pass the
//! density test with it. At the start of each pass every region of the list gets one, as a keeper
//! of regions no larger than itself: one region at a time, or eight at a time with AVX-512
//! (`x86::merge_reach_vectors`), where no branch waits on the division (one at a time, each region
//! takes a division and then branches on its quotient; the time is in `docs/low-level-speed.md`).

use crate::low_level::region::Region;
use crate::low_level::sort::RegionId;

/// Where a region's left edge and top row must lie to pass the density test with a keeper: from
/// the lowest, within a span (differences wrap, so that each is one unsigned compare).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct Reach {
    pub(crate) lowest_left: u16,
    pub(crate) left_span: u16,
    pub(crate) lowest_top: u16,
    pub(crate) top_span: u16,
}

/// More pixels than a row or column of any frame has (edges are 16-bit).
pub(crate) const BEYOND_ANY_FRAME: f64 = (1u32 << 17) as f64;

/// The relative margin a reach's bound is raised by: the quotient, its density product and its
/// product with a side are rounded by at most 2^-51 together, and the density test's own product
/// by 2^-53. A bound raised past an integer lets one more candidate through to the exact test.
pub(crate) const ROUNDING_MARGIN: f64 = 1.0 / (1u64 << 48) as f64;

impl Reach {
    /// The reach of `region` for regions of at most `largest_area` pixels, or none when no such
    /// region can pass with it. Passing needs (A + a) > density * W * H with a <= largest_area,
    /// W >= the region's width w and H >= its height h, so the union is less than
    /// (A + a) / (density * h) = q * w pixels wide and q * h high, with q = (A + a) / (density * w * h)
    /// (one division for both); a region left of `x2 + 1 - widest` or right of `x1 + widest - 1`
    /// would make it wider, and likewise for rows.
    pub(crate) fn of(region: &Region, largest_area: u32, density: f64) -> Option<Reach> {
        let (width, height) = (region.box_width() as f64, region.box_height() as f64);
        let most_area = (region.area as u64 + largest_area as u64) as f64;
        let per_pixel = if density > 0.0 { most_area / (density * width * height) } else { f64::INFINITY };
        let longest = |across: f64| {
            // Raised past its rounding, so that no region that passes is left out.
            let bound = per_pixel * across * (1.0 + ROUNDING_MARGIN);
            // The bound is positive, so truncating it is its floor; past the widest frame it is
            // cut, which changes no reach and keeps the edges' sums below from overflowing.
            bound.min(BEYOND_ANY_FRAME) as i64 + 1
        };
        let (widest, tallest) = (longest(width), longest(height));
        // Edges are 16-bit: a range is cut to them, and is empty if nothing is left.
        let range = |low: i64, high: i64| {
            let (low, high) = (low.max(0), high.min(u16::MAX.into()));
            (low <= high).then(|| (low as u16, (high - low) as u16))
        };
        let (lowest_left, left_span) = range(region.x2 as i64 + 1 - widest, region.x1 as i64 + widest - 1)?;
        let (lowest_top, top_span) = range(region.y2 as i64 + 1 - tallest, region.y1 as i64 + tallest - 1)?;
        Some(Reach { lowest_left, left_span, lowest_top, top_span })
    }
}

/// What a pass starts from, for each region of a list in list order: its left edge and top row,
/// its reach as a keeper of regions no larger than itself, and one bit (in words of 64) whether
/// that reach holds anything. Where it holds nothing the reach is unspecified.
pub(crate) struct KeeperReaches<'a> {
    pub(crate) left_edges: &'a mut [u16],
    pub(crate) top_rows: &'a mut [u16],
    pub(crate) reaches: &'a mut [Reach],
    pub(crate) reachable: &'a mut [u64],
}

/// The reach at list position `position` of laid-out `reaches` and their `reachable` bits, or none
/// where it holds nothing.
pub(crate) fn reach_at(reaches: &[Reach], reachable: &[u64], position: usize) -> Option<Reach> {
    (reachable[position / 64] >> (position % 64) & 1 != 0).then(|| reaches[position])
}

impl KeeperReaches<'_> {
    /// Checks that every part has room for `list_len` regions.
    pub(crate) fn assert_room(&self, list_len: usize) {
        assert!(self.left_edges.len() >= list_len && self.top_rows.len() >= list_len);
        assert!(self.reaches.len() >= list_len && self.reachable.len() >= list_len.div_ceil(64));
    }

    /// Sets the bits of `reachable` (those of regions `first..first + 64` that are set) from
    /// region `first`, clearing the word's earlier bits where `first` starts it: the words past
    /// the list's are never read, so none is cleared beforehand (a call to `memset` each).
    pub(crate) fn set_reachable(&mut self, first: usize, reachable: u64) {
        let word = &mut self.reachable[first / 64];
        let earlier = if first.is_multiple_of(64) { 0 } else { *word };
        *word = earlier | reachable << (first % 64);
    }
}

/// Fills `out` for `list` one region at a time.
pub(crate) fn lay_out_portably(list: &[RegionId], regions: &[Region], density: f64, mut out: KeeperReaches<'_>) {
    out.assert_room(list.len());
    for (position, &id) in list.iter().enumerate() {
        let region = &regions[id as usize];
        (out.left_edges[position], out.top_rows[position]) = (region.x1, region.y1);
        let reach = Reach::of(region, region.area, density);
        out.set_reachable(position, u64::from(reach.is_some()));
        if let Some(reach) = reach {
            out.reaches[position] = reach;
        }
    }
}
