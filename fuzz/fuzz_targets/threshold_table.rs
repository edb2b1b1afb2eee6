//! CMVision threshold maps (`.tm`): any bytes are read or refused, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    if let Ok(table) = cmpack_vision::ThresholdTable::parse_tm(bytes, std::path::Path::new("fuzz.tm")) {
        // What was read writes back and reads again as the same table.
        let again = cmpack_vision::ThresholdTable::parse_tm(&table.to_tm_bytes(), std::path::Path::new("again.tm"));
        assert_eq!(again.expect("a written table reads back").cells(), table.cells());
    }
});
