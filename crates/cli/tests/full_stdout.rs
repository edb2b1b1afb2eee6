//! Standard output that cannot be written (a full disk: Linux's `/dev/full`) is an error with exit
//! code 2 and one message naming it, never a panic (exit 101, "failed printing to stdout"), nor
//! a success: the help and the version fail like any other output.

#![cfg(target_os = "linux")]

use std::fs::File;
use std::process::Command;

#[test]
fn a_full_standard_output_is_an_error_not_a_panic() {
    let commands: [&[&str]; 9] = [
        &["--help"],
        &["-h"],
        &["--version"],
        &["see", "--help"],
        &["help", "match"],
        &["walk", "--velocity", "0.2,0,0", "--seconds", "3"],
        &["ik", "--leg", "lf", "--target", "0.0706,0.075,-0.1116"],
        &["fk", "--leg", "lf", "--angles", "0,0.2,0.8"],
        &["motion", "forward_kick"],
    ];
    for arguments in commands {
        let full = File::options().write(true).open("/dev/full").expect("/dev/full on Linux");
        let output = Command::new(env!("CARGO_BIN_EXE_cmpack"))
            .args(arguments)
            .stdout(full)
            .output()
            .expect("the cmpack binary runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{arguments:?}: {stderr}");
        assert!(stderr.contains("cannot write to standard output"), "{arguments:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{arguments:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{arguments:?}: {stderr}");
    }
}
