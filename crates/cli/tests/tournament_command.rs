//! `cmpack tournament` as a user runs it: a small tournament writes one JSON line per match and
//! the documented summary; played as two shards in separate processes and merged, it gives the
//! same summary.

use std::path::Path;
use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

/// Plays the test's tournament (4 matches of 2 x 3 s, two robots a side, modelled perception) or
/// one shard of it, writing the results and the summary.
fn play(shard: &str, results: &Path, summary: &Path) -> Output {
    let arguments = ["tournament", "--matches", "4", "--seed", "5", "--half-minutes", "0.05", "--players", "2"];
    let files = ["--shard", shard, "-o", results.to_str().unwrap(), "--summary", summary.to_str().unwrap()];
    let output = cmpack(&[&arguments[..], &files].concat());
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    output
}

fn read_json(path: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

#[test]
fn a_tournament_played_whole_or_as_two_merged_shards_sums_up_the_same() {
    let directory = tempfile::tempdir().unwrap();
    let file = |name: &str| directory.path().join(name);
    let whole = play("1/1", &file("whole.jsonl"), &file("whole.json"));
    let printed = String::from_utf8_lossy(&whole.stdout);
    assert!(printed.contains("cmpack (home) against chasers (away), 4 matches: goal difference"), "{printed}");
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(file("whole.jsonl"))
        .unwrap()
        .lines()
        .map(|line| serde_json::from_str(line).expect("a JSON line"))
        .collect();
    assert_eq!(lines.iter().map(|line| line["seed"].as_u64().unwrap()).collect::<Vec<_>>(), [5, 6, 7, 8]);
    assert!(lines.iter().all(|line| line["home"]["play"] == "cmpack" && line["away"]["play"] == "chasers"));
    let summary = read_json(&file("whole.json"));
    for key in ["matches", "home", "away", "goal_difference_mean", "ci95", "wins", "draws", "losses", "goals_for"] {
        assert!(!summary[key].is_null(), "{key} in {summary}");
    }
    assert_eq!(summary["matches"], 4);
    let decided = ["wins", "draws", "losses"].map(|key| summary[key].as_u64().unwrap()).iter().sum::<u64>();
    assert_eq!(decided, 4);

    // Two shards, each its own process, then merged.
    play("1/2", &file("a.jsonl"), &file("a.json"));
    play("2/2", &file("b.jsonl"), &file("b.json"));
    assert_eq!(read_json(&file("a.json"))["matches"], 2);
    let (a, b, merged) = (file("a.jsonl"), file("b.jsonl"), file("merged.json"));
    let merge = cmpack(&[
        "tournament",
        "merge",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--summary",
        merged.to_str().unwrap(),
    ]);
    assert!(merge.status.success(), "{}", String::from_utf8_lossy(&merge.stderr));
    assert_eq!(read_json(&merged), summary, "the merged shards sum up as the whole tournament");
    assert_eq!(String::from_utf8_lossy(&merge.stdout), printed);

    // A shard given twice is refused.
    let twice = cmpack(&["tournament", "merge", a.to_str().unwrap(), a.to_str().unwrap()]);
    assert_eq!(twice.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&twice.stderr).contains("is already in"));
}
