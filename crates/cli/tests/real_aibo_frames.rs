//! `cmpack see` and `cmpack sonar` on the real ERS-7 frames of `../shared/data/aibo`, with the
//! real `7general.tm` and `default.col`: the ERS-7's camera is taken from the frame size, and the
//! classes are found by name, not by their place in the file.

#[path = "../../vision/tests/shared_data/mod.rs"]
mod shared_data;

use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn see_and_sonar_take_the_real_ers7_frames_and_default_col() {
    let Some(data) = shared_data::aibo_data_dir("see_and_sonar_take_the_real_ers7_frames_and_default_col") else {
        return;
    };
    let file = |name: &str| data.join(name).to_str().unwrap().to_owned();
    let (table, colors) = (file("7general.tm"), file("default.col"));
    let directory = tempfile::tempdir().unwrap();
    let percepts = directory.path().join("percepts.json");
    let scan = directory.path().join("sonar.json");
    for frame in shared_data::FRAMES.map(file) {
        let table_options = ["--thresholds", table.as_str(), "--colors", colors.as_str(), "--head", "0,0,0"];
        let see = cmpack(&[&["see", frame.as_str(), "-o", percepts.to_str().unwrap()], &table_options[..]].concat());
        assert!(see.status.success(), "{frame}: {}", stderr(&see));
        assert!(stderr(&see).contains("no class named cyan, white, red"), "{frame}: {}", stderr(&see));
        let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&percepts).unwrap()).unwrap();
        assert!(json["ball"].is_object(), "{frame}: the orange ball of the lab scene is not seen: {json}");
        let sonar = cmpack(&[&["sonar", frame.as_str(), "-o", scan.to_str().unwrap()], &table_options[..]].concat());
        assert!(sonar.status.success(), "{frame}: {}", stderr(&sonar));
        let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&scan).unwrap()).unwrap();
        assert_eq!(json["lines"][0]["image_start"][0], 104.00000000000001, "{frame}: the ERS-7's image centre");
    }
    let frame = file("ers7-frame1.png");
    let wrong_camera = cmpack(&["see", &frame, "--camera", "ers210", "--head", "0,0,0"]);
    assert_eq!(wrong_camera.status.code(), Some(2));
    assert!(stderr(&wrong_camera).contains("the frame is 208x160, the ERS-210 camera's is 176x144"));
}

#[test]
fn a_test_without_the_real_files_says_so_on_the_terminal_not_in_captured_output() {
    let probe = "see_and_sonar_take_the_real_ers7_frames_and_default_col";
    let run = Command::new(std::env::current_exe().unwrap())
        .args([probe, "--exact"])
        .env("CMPACK_AIBO_DATA", "/nonexistent/aibo")
        .env_remove("CI")
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", stderr(&run));
    let shown = format!("{}{}", String::from_utf8_lossy(&run.stdout), stderr(&run));
    assert!(shown.contains(&format!("SKIPPED {probe}: /nonexistent/aibo is absent")), "{shown}");
    let under_ci = Command::new(std::env::current_exe().unwrap())
        .args([probe, "--exact"])
        .env("CMPACK_AIBO_DATA", "/nonexistent/aibo")
        .env("CI", "true")
        .output()
        .unwrap();
    assert!(!under_ci.status.success(), "absent files under CI=true must fail");
}
