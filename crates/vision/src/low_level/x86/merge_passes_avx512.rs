//! The merging passes compiled for AVX-512 F and BW, so that the candidate filter's compares are
//! inlined into them.

use crate::low_level::merge_passes::{self, CandidateFilter, MergeScratch};
use crate::low_level::region::Region;
use crate::low_level::runs::Run;
use crate::low_level::sort::RegionId;
use crate::low_level::x86::tokens::Avx512Token;

/// [`merge_passes::merge_in_passes`] with the AVX-512 filter; returns how many regions were
/// absorbed.
pub(crate) fn merge_in_passes(
    token: Avx512Token,
    list: &mut Vec<RegionId>,
    regions: &mut [Region],
    runs: &mut [Run],
    density: f64,
    scratch: &mut MergeScratch,
) -> usize {
    // SAFETY: the token proves the features.
    unsafe { merge_in_passes_kernel(token, list, regions, runs, density, scratch) }
}

/// The passes' body, compiled for AVX-512 F and BW.
#[target_feature(enable = "avx512f,avx512bw")]
unsafe fn merge_in_passes_kernel(
    token: Avx512Token,
    list: &mut Vec<RegionId>,
    regions: &mut [Region],
    runs: &mut [Run],
    density: f64,
    scratch: &mut MergeScratch,
) -> usize {
    merge_passes::merge_in_passes(list, regions, runs, density, scratch, CandidateFilter::Avx512(token))
}
