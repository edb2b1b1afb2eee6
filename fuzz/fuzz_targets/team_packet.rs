//! Team packets as received from the network, for the team the first byte names: any bytes
//! decode or are rejected, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let Some((&team, packet)) = bytes.split_first() else { return };
    let _ = cmpack_behavior::team_packet::decode(packet, team);
});
