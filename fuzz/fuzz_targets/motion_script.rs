//! Motion scripts: any text is parsed against the ERS-210's limits or refused, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let text = String::from_utf8_lossy(bytes);
    let body = cmpack_aibo::Ers210Body::default();
    let _ = cmpack_motion::MotionScript::parse(&text, std::path::Path::new("fuzz.txt"), &body);
});
