//! Replay files: any bytes are read or refused, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let _ = cmpack_sim::replay::read_replay(bytes);
});
