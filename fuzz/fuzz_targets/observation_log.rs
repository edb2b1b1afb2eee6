//! The JSON-lines observation log `cmpack localize` reads (the command's own parser, included
//! from the command's source): any text is read or refused, never a panic.
#![no_main]

#[path = "../../crates/cli/src/commands/localization/observation_log.rs"]
mod observation_log;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let text = String::from_utf8_lossy(bytes);
    let map = cmpack_localization::LandmarkMap::from_field(&cmpack_field::Field::default());
    let _ = observation_log::parse_observation_log(&text, std::path::Path::new("fuzz.jsonl"), &map);
});
