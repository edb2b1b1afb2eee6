//! The passes of region merging, shared by its builds: the layout of each pass's left edges, top
//! rows and reaches, the candidate filter, and the absorbing of the candidates that pass.

use crate::low_level::instruction_set::Kernels;
use crate::low_level::merge_reach::{KeeperReaches, Reach, lay_out_portably};
use crate::low_level::region::Region;
use crate::low_level::region::join_run_chains;
use crate::low_level::runs::Run;
use crate::low_level::sort::{RegionId, sort_largest_first_with};

/// True when `a` and `b` together cover more than `density` of the box that bounds them both.
pub fn passes_density_test(a: &Region, b: &Region, density: f64) -> bool {
    (a.area + b.area) as f64 > density * a.combined_box_area(b) as f64
}

#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::tokens::Avx512Token;
#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::{merge_filter, merge_reach_vectors};

/// Candidates the filter takes at once.
pub(crate) const FILTER_WIDTH: usize = 32;

/// Scratch space of [`merge_regions`](crate::merge_regions), reused from call to call.
#[derive(Debug, Clone, Default)]
pub struct MergeScratch {
    /// The left edge of each region of the list, in list order, then [`FILTER_WIDTH`] zeros, so
    /// that candidates are filtered many at a time without reading the regions (entries past
    /// those are left from longer lists).
    left_edges: Vec<u16>,
    /// The top row of each region of the list, likewise.
    top_rows: Vec<u16>,
    /// The reach of each region of the list as a keeper at the start of a pass.
    reaches: Vec<Reach>,
    /// One bit per region of the list, in words of 64: whether its reach holds anything.
    reachable: Vec<u64>,
    /// Sort keys for the list, sorted again after a pass that merged.
    keys: Vec<u64>,
}

/// The passes of [`merge_regions`](crate::merge_regions), with `filter`.
#[inline(always)]
pub(crate) fn merge_in_passes(
    list: &mut Vec<RegionId>,
    regions: &mut [Region],
    runs: &mut [Run],
    density: f64,
    scratch: &mut MergeScratch,
    filter: CandidateFilter,
) -> usize {
    let mut merged_total = 0;
    loop {
        scratch.index(list, regions, density, filter);
        let mut merged = 0;
        for position in 0..list.len() {
            if regions[list[position] as usize].area == 0 {
                continue;
            }
            merged += absorb_neighbours(list, position, regions, runs, density, scratch, filter);
        }
        if merged == 0 {
            return merged_total;
        }
        merged_total += merged;
        list.retain(|&id| regions[id as usize].area != 0);
        sort_largest_first_with(filter.kernels(), list, regions, &mut scratch.keys);
    }
}

impl MergeScratch {
    /// Lays out the left edges and top rows of `list`'s regions, and their reaches as keepers at
    /// the start of a pass, eight at a time with the AVX-512 build.
    fn index(&mut self, list: &[RegionId], regions: &[Region], density: f64, filter: CandidateFilter) {
        // The parts only grow: each colour's list has its own length, and a part grown again
        // after shrinking is filled again (a call to `memset`).
        let padded = list.len() + FILTER_WIDTH;
        if self.left_edges.len() < padded {
            self.left_edges.resize(padded, 0);
            self.top_rows.resize(padded, 0);
        }
        if self.reaches.len() < list.len() {
            self.reaches.resize(list.len(), Reach::default());
        }
        let words = list.len().div_ceil(64);
        if self.reachable.len() < words {
            self.reachable.resize(words, 0);
        }
        let out = KeeperReaches {
            left_edges: &mut self.left_edges[..list.len()],
            top_rows: &mut self.top_rows[..list.len()],
            reaches: &mut self.reaches[..list.len()],
            reachable: &mut self.reachable[..words],
        };
        match filter {
            #[cfg(target_arch = "x86_64")]
            CandidateFilter::Avx512(token) => merge_reach_vectors::lay_out(token, list, regions, density, out),
            CandidateFilter::Portable => lay_out_portably(list, regions, density, out),
        }
        // The filter's padding, as fixed-size arrays: a fill of a slice calls `memset`.
        for padding in [&mut self.left_edges[list.len()..padded], &mut self.top_rows[list.len()..padded]] {
            *<&mut [u16; FILTER_WIDTH]>::try_from(padding).expect("padded by the filter's width") = [0; FILTER_WIDTH];
        }
    }

    /// The reach of the region at list position `position` as a keeper at the start of the pass,
    /// or none when nothing can pass with it.
    fn reach_at(&self, position: usize) -> Option<Reach> {
        crate::low_level::merge_reach::reach_at(&self.reaches, &self.reachable, position)
    }

    /// The [`FILTER_WIDTH`] left edges and top rows from list position `first`.
    fn edges_from(&self, first: usize) -> (&[u16; FILTER_WIDTH], &[u16; FILTER_WIDTH]) {
        let lefts = self.left_edges[first..first + FILTER_WIDTH].try_into().expect("padded by the filter's width");
        let tops = self.top_rows[first..first + FILTER_WIDTH].try_into().expect("padded by the filter's width");
        (lefts, tops)
    }
}

/// The builds of the candidate filter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum CandidateFilter {
    /// Two compares of 32 lanes (AVX-512 BW).
    #[cfg(target_arch = "x86_64")]
    Avx512(Avx512Token),
    /// Any processor.
    Portable,
}

impl CandidateFilter {
    /// The filter of `kernels`.
    pub(crate) fn of(kernels: Kernels) -> CandidateFilter {
        match kernels {
            #[cfg(target_arch = "x86_64")]
            Kernels::Avx512(token) => CandidateFilter::Avx512(token),
            _ => CandidateFilter::Portable,
        }
    }

    /// The kernels the rest of merging (the sorting) uses with this filter.
    fn kernels(self) -> Kernels {
        match self {
            #[cfg(target_arch = "x86_64")]
            CandidateFilter::Avx512(token) => Kernels::Avx512(token),
            CandidateFilter::Portable => Kernels::Portable,
        }
    }

    /// The regions among `lefts` and `tops` (as bits) whose left edge and top row are within `reach`.
    #[inline]
    pub(crate) fn within(self, lefts: &[u16; FILTER_WIDTH], tops: &[u16; FILTER_WIDTH], reach: &Reach) -> u32 {
        match self {
            #[cfg(target_arch = "x86_64")]
            CandidateFilter::Avx512(token) => merge_filter::within(token, lefts, tops, reach),
            CandidateFilter::Portable => {
                let mut inside = 0;
                for bit in 0..FILTER_WIDTH {
                    let left_in = lefts[bit].wrapping_sub(reach.lowest_left) <= reach.left_span;
                    let top_in = tops[bit].wrapping_sub(reach.lowest_top) <= reach.top_span;
                    inside |= u32::from(left_in & top_in) << bit;
                }
                inside
            }
        }
    }
}

/// Offers the keeper at `position` in `list` every later region of the list, in list order,
/// again and again until none merges; each candidate is tested against the keeper as it has grown
/// so far, and only those within the grown keeper's reach are tested at all. Absorbed regions get
/// area 0.
#[inline(always)]
fn absorb_neighbours(
    list: &[RegionId],
    position: usize,
    regions: &mut [Region],
    runs: &mut [Run],
    density: f64,
    scratch: &MergeScratch,
    filter: CandidateFilter,
) -> usize {
    let kept = list[position] as usize;
    let pass_area = regions[kept].area;
    let mut absorbed_count = 0;
    let Some(mut reach) = scratch.reach_at(position) else { return 0 };
    loop {
        let mut grew = false;
        let mut first = position + 1;
        while first < list.len() {
            let (lefts, tops) = scratch.edges_from(first);
            let in_list = if list.len() - first < FILTER_WIDTH { (1 << (list.len() - first)) - 1 } else { u32::MAX };
            let mut candidates = filter.within(lefts, tops, &reach) & in_list;
            while candidates != 0 {
                let bit = candidates.trailing_zeros();
                let candidate = list[first + bit as usize] as usize;
                candidates &= candidates - 1;
                let other = regions[candidate];
                if other.area != 0 && passes_density_test(&regions[kept], &other, density) {
                    regions[kept].absorb(&other);
                    join_run_chains(&mut regions[kept], &other, runs);
                    regions[candidate].area = 0;
                    absorbed_count += 1;
                    grew = true;
                    // Grown, the keeper may pass with regions its old reach left out: the rest of
                    // the list is filtered again by the new reach.
                    let Some(grown) = Reach::of(&regions[kept], pass_area, density) else { return absorbed_count };
                    reach = grown;
                    let later_in_list = in_list & !((2u64 << bit) - 1) as u32;
                    candidates = filter.within(lefts, tops, &reach) & later_in_list;
                }
            }
            first += FILTER_WIDTH;
        }
        if !grew {
            return absorbed_count;
        }
    }
}
