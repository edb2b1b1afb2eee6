//! Raw planar YUV frames of a size given by the first two bytes: read or refused, never a panic.
#![no_main]

use cmpack_vision::{InputFormat, decode_yuv_image};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let [width, height, file @ ..] = bytes else { return };
    let size = (usize::from(*width), usize::from(*height));
    let _ = decode_yuv_image(file, InputFormat::YuvPlanar, Some(size), std::path::Path::new("fuzz.yuv"));
});
