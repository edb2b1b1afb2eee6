//! A keeper's reach in merging: where a region's left edge and top row must lie to pass the
//! density test with it. At the start of each pass every region of the list gets one, as a keeper
//! of regions no larger than itself: one region at a time, or eight at a time with AVX-512, where
//! no branch waits on the division (one at a time, each region took a division and then branches
//! on its quotient, about 1 us of a real frame's 154 regions).

use crate::Region;
use crate::color_lists::RegionId;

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
const BEYOND_ANY_FRAME: f64 = (1u32 << 17) as f64;

/// The relative margin a reach's bound is raised by: the quotient, its density product and its
/// product with a side are rounded by at most 2^-51 together, and the density test's own product
/// by 2^-53. A bound raised past an integer lets one more candidate through to the exact test.
const ROUNDING_MARGIN: f64 = 1.0 / (1u64 << 48) as f64;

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
    fn assert_room(&self, list_len: usize) {
        assert!(self.left_edges.len() >= list_len && self.top_rows.len() >= list_len);
        assert!(self.reaches.len() >= list_len && self.reachable.len() >= list_len.div_ceil(64));
    }

    /// Sets the bits of `reachable` (those of regions `first..first + 64` that are set) from
    /// region `first`, clearing the word's earlier bits where `first` starts it: the words past
    /// the list's are never read, so none is cleared beforehand (a call to `memset` each).
    fn set_reachable(&mut self, first: usize, reachable: u64) {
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

/// Fills `out` for `list` eight regions at a time, as [`lay_out_portably`] does, with the same
/// arithmetic in the same order (so the same roundings), the empty ranges found by compares.
///
/// # Safety
/// AVX2 and AVX-512 F must be present.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,avx512f")]
pub(crate) unsafe fn lay_out_with_avx512(
    list: &[RegionId],
    regions: &[Region],
    density: f64,
    mut out: KeeperReaches<'_>,
) {
    use std::arch::x86_64::*;
    const {
        use std::mem::offset_of;
        assert!(offset_of!(Region, area) == 16 && offset_of!(Region, x1) == 24 && offset_of!(Region, x2) == 26);
        assert!(offset_of!(Region, y2) == 28 && offset_of!(Region, y1) == 30 && size_of::<Region>() == 40);
        assert!(offset_of!(Reach, left_span) == 2 && offset_of!(Reach, lowest_top) == 4 && size_of::<Reach>() == 8);
    }
    out.assert_room(list.len());
    // Every 32-bit id is a region of a list of more than 2^32 regions.
    let region_count = u32::try_from(regions.len()).ok();
    let base = regions.as_ptr().cast::<u8>();
    let sixteen_bits = _mm256_set1_epi32(u16::MAX.into());
    let one = _mm256_set1_epi32(1);
    for first in (0..list.len()).step_by(8) {
        let present = (list.len() - first).min(8);
        let valid = ((1u32 << present) - 1) as __mmask8;
        // SAFETY: the mask selects entries of the list only.
        let ids = unsafe { _mm512_maskz_loadu_epi32(valid.into(), list.as_ptr().add(first).cast()) };
        if let Some(count) = region_count {
            let beyond = _mm512_mask_cmpge_epu32_mask(valid.into(), ids, _mm512_set1_epi32(count as i32));
            assert!(beyond == 0, "a list entry is not a region");
        }
        let ids = _mm512_cvtepu32_epi64(_mm512_castsi512_si256(ids));
        // Each region's byte offset, 40 bytes a region.
        let offsets = _mm512_add_epi64(_mm512_slli_epi64::<5>(ids), _mm512_slli_epi64::<3>(ids));
        // SAFETY: the valid lanes' regions are in the slice (checked above); their area and box
        // fields are at the offsets asserted above.
        let (boxes, areas) = unsafe {
            (
                _mm512_mask_i64gather_epi64::<1>(_mm512_setzero_si512(), valid, offsets, base.add(24).cast()),
                _mm512_mask_i64gather_epi32::<1>(_mm256_setzero_si256(), valid, offsets, base.add(16).cast()),
            )
        };
        // The box's fields in 32-bit lanes: [x1, x2, y2, y1] at 16 bits each in the 64-bit lanes.
        let field = |shifted: __m512i| _mm256_and_si256(_mm512_cvtepi64_epi32(shifted), sixteen_bits);
        let (x1, x2) = (field(boxes), field(_mm512_srli_epi64::<16>(boxes)));
        let (y2, y1) = (field(_mm512_srli_epi64::<32>(boxes)), field(_mm512_srli_epi64::<48>(boxes)));
        // Widths and heights as `box_width` makes them: 16-bit differences, plus one.
        let side = |low: __m256i, high: __m256i| {
            _mm512_cvtepi32_pd(_mm256_add_epi32(_mm256_and_si256(_mm256_sub_epi32(high, low), sixteen_bits), one))
        };
        let (width, height) = (side(x1, x2), side(y1, y2));
        let area = _mm512_cvtepu32_pd(areas);
        let per_pixel = if density > 0.0 {
            let most_area = _mm512_add_pd(area, area);
            _mm512_div_pd(most_area, _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(density), width), height))
        } else {
            _mm512_set1_pd(f64::INFINITY)
        };
        let longest = |across: __m512d| {
            let bound = _mm512_mul_pd(_mm512_mul_pd(per_pixel, across), _mm512_set1_pd(1.0 + ROUNDING_MARGIN));
            // `min` takes its second operand where the first is not a number, as `f64::min` does.
            let cut = _mm512_min_pd(bound, _mm512_set1_pd(BEYOND_ANY_FRAME));
            _mm256_add_epi32(_mm512_cvttpd_epi32(cut), one)
        };
        // Each range cut to 16-bit edges, as [lowest, span] in a 32-bit lane, and where it is empty.
        let range = |low: __m256i, high: __m256i| {
            let (low, high) = (_mm256_max_epi32(low, _mm256_setzero_si256()), _mm256_min_epi32(high, sixteen_bits));
            let empty = _mm256_cmpgt_epi32(low, high);
            (_mm256_or_si256(low, _mm256_slli_epi32::<16>(_mm256_sub_epi32(high, low))), empty)
        };
        // From `longest` before the last edge to `longest` after the first.
        let range_of = |first: __m256i, last: __m256i, longest: __m256i| {
            let low = _mm256_sub_epi32(_mm256_add_epi32(last, one), longest);
            range(low, _mm256_sub_epi32(_mm256_add_epi32(first, longest), one))
        };
        let (left, no_left) = range_of(x1, x2, longest(width));
        let (top, no_top) = range_of(y1, y2, longest(height));
        let reaches = _mm512_or_si512(_mm512_cvtepu32_epi64(left), _mm512_slli_epi64::<32>(_mm512_cvtepu32_epi64(top)));
        let empty = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_or_si256(no_left, no_top))) as u64;
        // SAFETY: the parts have room for the list (checked by `assert_room`); the masks select
        // entries of it only; a reach is four 16-bit fields in that order (asserted above).
        unsafe {
            _mm512_mask_cvtepi64_storeu_epi16(out.left_edges.as_mut_ptr().add(first).cast(), valid, boxes);
            let tops = _mm512_srli_epi64::<48>(boxes);
            _mm512_mask_cvtepi64_storeu_epi16(out.top_rows.as_mut_ptr().add(first).cast(), valid, tops);
            _mm512_mask_storeu_epi64(out.reaches.as_mut_ptr().add(first).cast(), valid, reaches);
        }
        out.set_reachable(first, u64::from(valid) & !empty);
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::{NO_RUN, Run};

    /// Each part of the laid-out reaches, the reaches only where they hold something.
    type LaidOut = (Vec<u16>, Vec<u16>, Vec<Option<Reach>>);

    fn lay_out(list: &[RegionId], regions: &[Region], density: f64, vectors: bool) -> LaidOut {
        let (mut left_edges, mut top_rows) = (vec![0xeeee; list.len()], vec![0xeeee; list.len()]);
        let (mut reaches, mut reachable) =
            (vec![Reach::default(); list.len()], vec![u64::MAX; list.len().div_ceil(64)]);
        let out = KeeperReaches {
            left_edges: &mut left_edges,
            top_rows: &mut top_rows,
            reaches: &mut reaches,
            reachable: &mut reachable,
        };
        if vectors {
            // SAFETY: the features were checked by the caller.
            unsafe { lay_out_with_avx512(list, regions, density, out) };
        } else {
            lay_out_portably(list, regions, density, out);
        }
        let reaches = (0..list.len()).map(|position| reach_at(&reaches, &reachable, position));
        (left_edges, top_rows, reaches.collect())
    }

    #[test]
    fn the_vector_reaches_are_the_portable_ones() {
        if !(is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("avx2")) {
            eprintln!("skipped: this processor has no AVX-512");
            return;
        }
        let mut next_byte = crate::test_bytes::byte_source(0x1f83_d9ab_fb41_bd6b);
        let mut next_word = || u16::from_le_bytes([next_byte(), next_byte()]);
        // Boxes anywhere in 16 bits, of any size, with areas up to the box's and beyond 32 bits'
        // half (whose doubling needs 33).
        let regions: Vec<Region> = (0..500)
            .map(|index| {
                let (x1, y1) = (next_word(), next_word());
                let (x2, y2) =
                    (x1.saturating_add(next_word() >> (next_word() % 16)), y1.saturating_add(next_word() % 40));
                let run = Run { x: x1, y: y1, width: 1, color: 1, parent: index, next: NO_RUN };
                let area = match index % 3 {
                    0 => 1 + u32::from(next_word()) % ((x2 - x1) as u32 + 1),
                    1 => u32::MAX - u32::from(next_word()),
                    _ => u32::from(next_word()) << 8,
                };
                Region { x2, y2, area, ..Region::from_run(&run, index) }
            })
            .collect();
        let (mut reachable, mut unreachable) = (0, 0);
        for (round, density) in
            [0.0, -1.0, f64::NAN, 1e-300, 1e-9, 0.3, 0.75, 0.999, 1.0, 3.0, f64::INFINITY].into_iter().enumerate()
        {
            // Lists of every length up to past a word of bits, the regions in a shuffled order.
            for length in [0, 1, 7, 8, 9, 63, 64, 65, 130] {
                let list: Vec<RegionId> =
                    (0..length).map(|position| ((position * 37 + round * 11) % regions.len()) as RegionId).collect();
                let portable = lay_out(&list, &regions, density, false);
                assert_eq!(lay_out(&list, &regions, density, true), portable, "density {density}, {length} regions");
                reachable += portable.2.iter().filter(|reach| reach.is_some()).count();
                unreachable += portable.2.iter().filter(|reach| reach.is_none()).count();
            }
        }
        assert!(reachable > 1000 && unreachable > 500, "{reachable} reachable, {unreachable} not");
    }
}
