//! `cmpack plot radial` end to end: a short walk writes a picture of the asked-for size and reports
//! the walls it holds; bad values exit with code 2 and a message naming them, and write nothing.

use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn a_short_walk_draws_the_model_and_reports_both_walls() {
    let directory = tempfile::tempdir().unwrap();
    let picture = directory.path().join("radial.png");
    let output = cmpack(&["plot", "radial", "--seconds", "1", "--size", "300", "-o", picture.to_str().unwrap()]);
    assert!(output.status.success(), "{}", stderr(&output));
    let image = image::open(&picture).unwrap();
    assert_eq!((image.width(), image.height()), (300, 300));
    let report = String::from_utf8_lossy(&output.stdout).into_owned();
    assert!(report.starts_with("26 frames"), "{report}");
    let walls = report.lines().find(|line| line.starts_with("wall")).unwrap_or_else(|| panic!("{report}"));
    assert!(walls.contains("in 2 runs"), "{walls}");
}

#[test]
fn bad_values_exit_2_and_write_nothing() {
    let directory = tempfile::tempdir().unwrap();
    let picture = directory.path().join("radial.png");
    let path = picture.to_str().unwrap();
    let output = cmpack(&["plot", "radial", "--seconds", "0", "-o", path]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("--seconds"), "{}", stderr(&output));
    let parameters = directory.path().join("radial.toml");
    std::fs::write(&parameters, "max_age = 2.0\nmax_agee = 1.0\n").unwrap();
    let output = cmpack(&["plot", "radial", "--radial-parameters", parameters.to_str().unwrap(), "-o", path]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("max_agee"), "{}", stderr(&output));
    std::fs::write(&parameters, "erase_margin = 0.7\n").unwrap();
    let output = cmpack(&["plot", "radial", "--radial-parameters", parameters.to_str().unwrap(), "-o", path]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("radial.toml:1: erase_margin"), "{}", stderr(&output));
    let output = cmpack(&["plot", "radial", "--corridor-width", "0.5", "-o", path]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("corridor"), "{}", stderr(&output));
    assert!(!picture.exists());
}
