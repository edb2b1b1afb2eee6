//! A reader that stops early (`cmpack ... | head`) ends the command quietly: no panic, no error.

#![cfg(unix)]

use std::io::Read;
use std::os::unix::process::ExitStatusExt;
use std::process::{Command, Stdio};

#[test]
fn output_into_a_pipe_closed_early_ends_the_command_quietly() {
    // A minute of walking traces 7500 rows, far more than a pipe holds.
    let mut child = Command::new(env!("CARGO_BIN_EXE_cmpack"))
        .args(["walk", "--velocity", "0.2,0,0", "--seconds", "60", "--trace", "/dev/stdout"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the cmpack binary runs");
    let mut first_bytes = [0u8; 64];
    child.stdout.take().expect("piped stdout").read_exact(&mut first_bytes).expect("output arrives");
    let output = child.wait_with_output().expect("the command ends");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.is_empty(), "nothing on stderr, got: {stderr}");
    assert_eq!(output.status.signal(), Some(libc::SIGPIPE), "ended by the closed pipe: {:?}", output.status);
}
