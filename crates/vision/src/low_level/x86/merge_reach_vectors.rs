//! A keeper's reach in merging eight regions at a time with AVX-512, where no branch waits on the
//! division (see `merge_reach`).

use std::arch::x86_64::*;

use crate::low_level::merge_reach::{BEYOND_ANY_FRAME, KeeperReaches, ROUNDING_MARGIN, Reach};
#[cfg(test)]
use crate::low_level::merge_reach::{lay_out_portably, reach_at};
use crate::low_level::region::Region;
use crate::low_level::sort::RegionId;
use crate::low_level::x86::tokens::Avx512Token;

/// Fills `out` for `list` eight regions at a time, as [`lay_out_portably`] does, with the same
/// arithmetic in the same order (so the same roundings), the empty ranges found by compares.
pub(crate) fn lay_out(token: Avx512Token, list: &[RegionId], regions: &[Region], density: f64, out: KeeperReaches<'_>) {
    let _ = token;
    // SAFETY: the token proves the features.
    unsafe { lay_out_kernel(list, regions, density, out) }
}

/// [`lay_out`]'s body.
///
/// # Safety
/// AVX2 and AVX-512 F must be present.
#[target_feature(enable = "avx2,avx512f")]
unsafe fn lay_out_kernel(list: &[RegionId], regions: &[Region], density: f64, mut out: KeeperReaches<'_>) {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::runs::{NO_RUN, Run};

    /// Each part of the laid-out reaches, the reaches only where they hold something.
    type LaidOut = (Vec<u16>, Vec<u16>, Vec<Option<Reach>>);

    fn laid_out(list: &[RegionId], regions: &[Region], density: f64, vectors: Option<Avx512Token>) -> LaidOut {
        let (mut left_edges, mut top_rows) = (vec![0xeeee; list.len()], vec![0xeeee; list.len()]);
        let (mut reaches, mut reachable) =
            (vec![Reach::default(); list.len()], vec![u64::MAX; list.len().div_ceil(64)]);
        let out = KeeperReaches {
            left_edges: &mut left_edges,
            top_rows: &mut top_rows,
            reaches: &mut reaches,
            reachable: &mut reachable,
        };
        match vectors {
            Some(token) => lay_out(token, list, regions, density, out),
            None => lay_out_portably(list, regions, density, out),
        }
        let reaches = (0..list.len()).map(|position| reach_at(&reaches, &reachable, position));
        (left_edges, top_rows, reaches.collect())
    }

    #[test]
    fn the_vector_reaches_are_the_portable_ones() {
        let Some(token) = Avx512Token::detect() else {
            eprintln!("skipped: the avx512 reaches (this processor has no AVX-512)");
            return;
        };
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x1f83_d9ab_fb41_bd6b);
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
                let portable = laid_out(&list, &regions, density, None);
                assert_eq!(
                    laid_out(&list, &regions, density, Some(token)),
                    portable,
                    "density {density}, {length} regions"
                );
                reachable += portable.2.iter().filter(|reach| reach.is_some()).count();
                unreachable += portable.2.iter().filter(|reach| reach.is_none()).count();
            }
        }
        assert!(reachable > 1000 && unreachable > 500, "{reachable} reachable, {unreachable} not");
    }
}
