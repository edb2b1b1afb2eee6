//! CMVision colour-class files (`.col`): any text is read or refused, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let text = String::from_utf8_lossy(bytes);
    let _ = cmpack_vision::ColorClasses::parse_col(&text, std::path::Path::new("fuzz.col"));
});
