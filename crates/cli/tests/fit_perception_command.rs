//! `cmpack fit perception` as a user runs it: too few views, or an output that is not TOML, are exit
//! code 2, a message, and no file (a fit that succeeds renders thousands of views: the shipped
//! file's test in cmpack-sim makes one).

use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn too_few_views_or_a_file_that_is_not_toml_are_refused() {
    let directory = tempfile::tempdir().unwrap();
    let noise = directory.path().join("perception.toml");
    for (arguments, expected) in [
        (vec!["fit", "perception", "--frames", "20", "-o", noise.to_str().unwrap()], "render more views (--frames)"),
        (vec!["fit", "perception", "--frames", "5", "-o", "noise.json"], ".toml"),
        (vec!["fit", "perception", "--frames", "0", "-o", noise.to_str().unwrap()], "--frames"),
    ] {
        let output = cmpack(&arguments);
        assert_eq!(output.status.code(), Some(2), "{arguments:?}: {}", stderr(&output));
        assert!(stderr(&output).contains(expected), "{arguments:?}: {}", stderr(&output));
        assert!(!noise.exists());
    }
}
