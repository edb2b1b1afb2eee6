//! The x86-64 kernels of the low-level stages, named by stage and method. Each is compiled for an
//! instruction set with `#[target_feature]` and takes that set's token from [`tokens`], so that it
//! is only called where detection found the instructions.

pub(crate) mod classify_gather;
pub(crate) mod classify_loads;
pub(crate) mod encode_parents_by_rank;
pub(crate) mod encode_scalar_loop;
pub(crate) mod encode_segment_starts;
pub(crate) mod encode_segments_avx2;
pub(crate) mod encode_vectors;
pub(crate) mod extract_regions_avx2;
pub(crate) mod extract_regions_sums;
pub(crate) mod flat_marks_avx512;
pub(crate) mod merge_filter;
pub(crate) mod merge_passes_avx512;
pub(crate) mod merge_reach_vectors;
pub(crate) mod row_masks_compare;
pub(crate) mod row_masks_compress;
pub(crate) mod sort_network;
pub(crate) mod tokens;
