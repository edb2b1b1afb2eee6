//! PNG (and JPEG) frames, read as YUV-in-PNG or as RGB as the first byte says: decoded or
//! refused, never a panic.
#![no_main]

use cmpack_vision::{InputFormat, decode_yuv_image};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let Some((&choice, file)) = bytes.split_first() else { return };
    let format = if choice & 1 == 0 { InputFormat::YuvPng } else { InputFormat::Rgb };
    let size = (choice & 2 != 0).then_some((176, 144));
    let _ = decode_yuv_image(file, format, size, std::path::Path::new("fuzz.png"));
});
