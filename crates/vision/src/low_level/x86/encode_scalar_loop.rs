//! The scalar segment loop (`segment_loop`) compiled for the AVX2 level, whose bit instructions
//! (`tzcnt`, `bzhi`, `shrx`, `popcnt`) and wide stores it is made of (for rows wider than the
//! vector loop takes), and for the AVX-512 level, which also
//! lists each row's segment starts by compressing a word at a time (for rows wider than the
//! vector loop takes).

use crate::low_level::row_masks::list_set_bits;
use crate::low_level::runs::Run;
use crate::low_level::segment_loop::{RowRunMaps, encode_rows};
use crate::low_level::x86::row_masks_compress::list_set_bits_kernel;
use crate::low_level::x86::tokens::{Avx2Token, Avx512Token};

/// [`encode_rows`] with the AVX2 level's instructions.
pub(crate) fn encode_rows_avx2(
    token: Avx2Token,
    color_map: &[u8],
    width: usize,
    runs: &mut Vec<Run>,
    maps: &mut RowRunMaps,
) -> usize {
    let _ = token;
    // SAFETY: the token proves the features.
    unsafe { encode_rows_avx2_kernel(color_map, width, runs, maps) }
}

/// [`encode_rows`] with the AVX-512 level's instructions and listing.
pub(crate) fn encode_rows_avx512(
    token: Avx512Token,
    color_map: &[u8],
    width: usize,
    runs: &mut Vec<Run>,
    maps: &mut RowRunMaps,
) -> usize {
    let _ = token;
    // SAFETY: the token proves the features.
    unsafe { encode_rows_avx512_kernel(color_map, width, runs, maps) }
}

/// [`encode_rows_avx2`]'s body.
#[target_feature(enable = "bmi1,bmi2,avx2,lzcnt,popcnt")]
unsafe fn encode_rows_avx2_kernel(color_map: &[u8], width: usize, runs: &mut Vec<Run>, maps: &mut RowRunMaps) -> usize {
    let RowRunMaps { masks, segment_starts, pixel_maps, .. } = maps;
    encode_rows(color_map, width, runs, masks, segment_starts, pixel_maps, list_set_bits)
}

/// [`encode_rows_avx512`]'s body.
#[target_feature(enable = "bmi1,bmi2,avx2,popcnt,avx512f,avx512bw,avx512vbmi2")]
unsafe fn encode_rows_avx512_kernel(
    color_map: &[u8],
    width: usize,
    runs: &mut Vec<Run>,
    maps: &mut RowRunMaps,
) -> usize {
    // The listing is compiled with this function's features, so it is called as any function.
    let RowRunMaps { masks, segment_starts, pixel_maps, .. } = maps;
    encode_rows(color_map, width, runs, masks, segment_starts, pixel_maps, |words, pixels| {
        list_set_bits_kernel(words, pixels)
    })
}
