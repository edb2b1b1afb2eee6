//! The segment loop's parents kept per segment rather than per pixel, for the AVX2 vector loop
//! (`encode_segments_avx2`), which gives eight segments their parents in one store and finds the
//! runs above in vectors, and joins the rest one by one through these: the run above a pixel is
//! found by its rank among the row above's segments, the segment starts up to it counted by
//! `popcnt` (a row's segments before each of its mask words counted once a row).

use crate::low_level::segment_loop::{ParentsOfRow, RowsOfParents};

/// The parents given to each segment of the even rows and of the odd rows, and the segments
/// before each mask word of each, reused from frame to frame.
#[derive(Debug, Clone, Default)]
pub(crate) struct SegmentParents {
    /// The even rows' parents, then the odd rows'.
    parents: [Vec<u32>; 2],
    /// The even rows' segments before each word, then the odd rows'.
    ranks: [Vec<u32>; 2],
}

/// Entries past a row's segments, for a vector store of eight parents from any segment.
pub(crate) const SLACK: usize = 8;

/// One row's view of [`SegmentParents`].
pub(crate) struct SegmentParentsRow<'a> {
    /// The row above's start words (the row's own on the first row).
    starts_above: &'a [u64],
    /// The row above's segments before each of its words.
    ranks_above: &'a [u32],
    /// The parent given to each segment of the row above, and [`SLACK`] entries more.
    pub(crate) parents_above: &'a [u32],
    /// The parent given to each segment of this row, being filled, and [`SLACK`] entries more.
    pub(crate) parents: &'a mut [u32],
}

impl RowsOfParents for SegmentParents {
    type Row<'a> = SegmentParentsRow<'a>;

    #[inline(always)]
    fn row<'a>(&'a mut self, width: usize, y: usize, starts: &[u64], starts_above: &'a [u64]) -> SegmentParentsRow<'a> {
        let (current, other) = (y % 2, 1 - y % 2);
        for parity in [current, other] {
            self.parents[parity].resize(width + SLACK, 0);
            self.ranks[parity].resize(starts.len(), 0);
        }
        let mut before = 0;
        for (rank, word) in self.ranks[current].iter_mut().zip(starts) {
            *rank = before;
            before += word.count_ones();
        }
        let [even_parents, odd_parents] = &mut self.parents;
        let (parents_above, parents) =
            if current == 0 { (&*odd_parents, even_parents) } else { (&*even_parents, odd_parents) };
        // The first row reads its own starts as the row above's, so its counts too.
        let ranks_above = &self.ranks[if y > 0 { other } else { current }];
        SegmentParentsRow { starts_above, ranks_above, parents_above, parents }
    }
}

impl ParentsOfRow for SegmentParentsRow<'_> {
    /// The segment of the row above that holds `x` is the count of its starts up to `x`, less one
    /// (pixel 0 starts a segment, so the count is at least one).
    #[inline(always)]
    fn above(&self, x: usize) -> u32 {
        let word = x / 64;
        let up_to_x = self.starts_above[word] & (u64::MAX >> (63 - x % 64));
        self.parents_above[(self.ranks_above[word] + up_to_x.count_ones() - 1) as usize]
    }

    #[inline(always)]
    fn give(&mut self, segment: usize, _start: usize, _end: usize, parent: u32) {
        self.parents[segment] = parent;
    }
}
