//! `cmpack match` and `cmpack replay` as a user runs them: a short match writes the result and the
//! replay in the documented shapes, with the perception it was played with; the replay is
//! summarised and exported; bad arguments and a replay of another version are exit code 2 and a
//! message.

use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

#[test]
fn a_short_match_reports_the_score_the_events_and_every_robot() {
    let directory = tempfile::tempdir().unwrap();
    let json = directory.path().join("result.json");
    let replay = directory.path().join("match.replay");
    let (json_path, replay_path) = (json.to_str().unwrap(), replay.to_str().unwrap());
    let arguments = ["match", "--half-minutes", "0.1", "--players", "2", "--seed", "3", "--json", json_path];
    let output = cmpack(&[&arguments[..], &["-o", replay_path]].concat());
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    check_the_replay(&replay, directory.path());
    assert!(
        String::from_utf8_lossy(&output.stdout).contains("cmpack (home, red)"),
        "the CMPack team plays at home by default"
    );
    let result: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(
        (result["home"].as_str(), result["away"].as_str(), result["seed"].as_u64()),
        (Some("cmpack"), Some("chasers"), Some(3))
    );
    assert_eq!(result["perception"], "rendered");
    assert_eq!(result["score"].as_array().unwrap().len(), 2);
    let events = result["events"].as_array().unwrap();
    let kinds: Vec<&str> = events.iter().filter_map(|event| event["kind"].as_str()).collect();
    assert_eq!(kinds.first(), Some(&"half_started"));
    assert_eq!(kinds.last(), Some(&"finished"));
    assert!(events.iter().all(|event| event["t"].is_number()));
    let players = result["players"].as_array().unwrap();
    assert_eq!(players.len(), 4);
    for key in [
        "team",
        "player",
        "distance_walked_m",
        "ball_touches",
        "kicks",
        "goals",
        "penalties",
        "localization_error_mean_m",
        "saw_ball_fraction",
    ] {
        assert!(players.iter().all(|player| !player[key].is_null()), "{key}");
    }
}

/// `replay info` summarises the replay of a match of 2 x 6 s with 2 robots a side; `replay export`
/// writes its frames and events as JSON lines; a replay of another version is refused.
fn check_the_replay(replay: &std::path::Path, directory: &std::path::Path) {
    let info = cmpack(&["replay", "info", replay.to_str().unwrap()]);
    assert!(info.status.success(), "{}", String::from_utf8_lossy(&info.stderr));
    let text = String::from_utf8_lossy(&info.stdout);
    for expected in ["version 2", "cmpack (home, red)", "seed 3, rendered perception", "frames at 25 Hz", "1 finished"]
    {
        assert!(text.contains(expected), "{expected:?} in {text}");
    }
    assert_eq!(text.lines().filter(|line| line.starts_with("home ") || line.starts_with("away ")).count(), 4);
    let frames = directory.join("frames.jsonl");
    let export = cmpack(&["replay", "export", replay.to_str().unwrap(), "-o", frames.to_str().unwrap()]);
    assert!(export.status.success(), "{}", String::from_utf8_lossy(&export.stderr));
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(&frames)
        .unwrap()
        .lines()
        .map(|line| serde_json::from_str(line).expect("a JSON line"))
        .collect();
    let (events, frames): (Vec<_>, Vec<_>) = lines.iter().partition(|line| line.get("event").is_some());
    assert!(frames.len() > 25 * 12, "{} frames", frames.len());
    let robot = &frames[0]["robots"][0];
    for key in ["team", "player", "x", "y", "theta", "penalised"] {
        assert!(!robot[key].is_null(), "{key} in {robot}");
    }
    assert_eq!(frames[0]["ball"].as_array().map(Vec::len), Some(2));
    assert_eq!(events.first().unwrap()["event"], "half_started");
    assert_eq!(events.last().unwrap()["event"], "finished");
    let times: Vec<f64> = lines.iter().map(|line| line["t"].as_f64().unwrap()).collect();
    assert!(times.windows(2).all(|pair| pair[0] <= pair[1]), "in the order of match time");
    let future = directory.join("future.replay");
    std::fs::write(&future, rewrite_version(&std::fs::read(replay).unwrap())).unwrap();
    let refused = cmpack(&["replay", "info", future.to_str().unwrap()]);
    assert_eq!(refused.status.code(), Some(2));
    let message = String::from_utf8_lossy(&refused.stderr);
    assert!(message.contains("future.replay: line 1: replay version 99"), "{message}");
}

/// The replay `gzip` with its header saying version 99.
fn rewrite_version(gzip: &[u8]) -> Vec<u8> {
    use std::io::{Read, Write};
    let mut text = String::new();
    flate2::read::GzDecoder::new(gzip).read_to_string(&mut text).unwrap();
    let current = format!(r#""version":{}"#, cmpack_sim::replay::REPLAY_VERSION);
    assert!(text.contains(&current), "the header says its version");
    let text = text.replacen(&current, r#""version":99"#, 1);
    let mut out = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    out.write_all(text.as_bytes()).unwrap();
    out.finish().unwrap()
}

#[test]
fn a_modelled_match_says_so_in_its_result() {
    let directory = tempfile::tempdir().unwrap();
    let json = directory.path().join("modelled.json");
    let arguments = ["match", "--half-minutes", "0.1", "--players", "2", "--perception", "modelled", "--json"];
    let output = cmpack(&[&arguments[..], &[json.to_str().unwrap()]].concat());
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let result: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(result["perception"], "modelled");
    assert_eq!(result["players"].as_array().unwrap().len(), 4);
}

#[test]
fn bad_arguments_are_refused_with_a_message() {
    for (arguments, expected) in [
        (vec!["match", "--half-minutes", "0"], "expected a number more than 0 and at most 60"),
        (vec!["match", "--players", "5"], "expected a whole number from 1 to 4"),
        (vec!["match", "--perception", "imagined"], "invalid value 'imagined'"),
        (vec!["match", "--json", "/nonexistent/result.json"], "does not exist"),
        (vec!["match", "-o", "/nonexistent/match.replay"], "--output /nonexistent/match.replay"),
        (vec!["match", "--home", "robots"], "invalid value 'robots'"),
        (vec!["match", "--record-camera", "home:5", "-o", "m.replay"], "expected TEAM:PLAYER"),
        (vec!["match", "--record-camera", "3", "-o", "m.replay"], "e.g. home:3"),
        (vec!["match", "--record-camera", "home:3"], "give -o or --html"),
        (vec!["match", "--record-camera", "home:3", "--players", "2", "-o", "m.replay"], "player 3 does not play"),
        (
            vec!["match", "--record-camera", "away:1", "--perception", "modelled", "--html", "m.html"],
            "only with --perception rendered",
        ),
        (vec!["tournament", "-o", "/tmp/results.jsonl"], "--matches is required"),
        (vec!["tournament", "--matches", "2", "--shard", "3/2", "-o", "r.jsonl"], "expected I/N"),
        (vec!["tournament", "--matches", "2", "-o", "/nonexistent/r.jsonl"], "does not exist"),
        (vec!["tournament", "merge", "Cargo.toml"], "Cargo.toml line 1: expected a match's result"),
        (vec!["match", "--team-play", "/nonexistent/team_play.toml"], "/nonexistent/team_play.toml"),
        (vec!["tournament", "--matches", "1", "-o", "r.jsonl", "--potential-fields", "Cargo.toml"], "Cargo.toml"),
        (vec!["replay", "info", "/nonexistent.replay"], "/nonexistent.replay: cannot open"),
        (vec!["replay", "info", "Cargo.toml"], "Cargo.toml: not a cmpack replay"),
    ] {
        let output = cmpack(&arguments);
        assert_eq!(output.status.code(), Some(2), "{arguments:?}");
        assert!(
            String::from_utf8_lossy(&output.stderr).contains(expected),
            "{arguments:?}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
}
