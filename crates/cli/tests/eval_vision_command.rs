//! `cmpack eval vision` end to end on a few frames: the table and the JSON report, the same seed
//! giving the same report, and a bad frame count refused with exit code 2.

use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

#[test]
fn a_short_evaluation_reports_every_kind_of_object_and_repeats_for_the_same_seed() {
    let directory = tempfile::tempdir().unwrap();
    let report = |name: &str| {
        let path = directory.path().join(name);
        let output = cmpack(&["eval", "vision", "--frames", "40", "--seed", "5", "-o", path.to_str().unwrap()]);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let table = String::from_utf8_lossy(&output.stdout).into_owned();
        (std::fs::read(path).unwrap(), table)
    };
    let (first, table) = report("first.json");
    assert!(table.contains("ball") && table.contains("goal edges") && table.contains("marker identity"), "{table}");
    let json: serde_json::Value = serde_json::from_slice(&first).unwrap();
    assert_eq!(json["frames"], 40);
    for kind in ["ball", "markers", "goal_edges", "goal_centres", "robots"] {
        let eligible = json[kind]["eligible"].as_u64().unwrap();
        assert!(json[kind]["detected"].as_u64().unwrap() <= eligible, "{kind}");
    }
    assert!(json["ball"]["eligible"].as_u64().unwrap() > 0, "some of 40 views show the ball");
    assert_eq!(report("second.json").0, first);
}

#[test]
fn zero_frames_are_refused() {
    let output = cmpack(&["eval", "vision", "--frames", "0"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("--frames"));
}
