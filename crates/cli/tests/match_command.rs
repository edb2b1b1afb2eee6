//! `cmpack match` as a user runs it: a short match writes the result in the documented shape, with
//! the perception it was played with; bad arguments are exit code 2 and a message.

use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

#[test]
fn a_short_match_reports_the_score_the_events_and_every_robot() {
    let directory = tempfile::tempdir().unwrap();
    let json = directory.path().join("result.json");
    let output =
        cmpack(&["match", "--half-minutes", "0.1", "--players", "2", "--seed", "3", "--json", json.to_str().unwrap()]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(String::from_utf8_lossy(&output.stdout).contains("chasers (home, red)"));
    let result: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(
        (result["home"].as_str(), result["away"].as_str(), result["seed"].as_u64()),
        (Some("chasers"), Some("chasers"), Some(3))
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
        (vec!["match", "--half-minutes", "0"], "--half-minutes 0"),
        (vec!["match", "--players", "5"], "5 is not in 1..=4"),
        (vec!["match", "--perception", "imagined"], "invalid value 'imagined'"),
        (vec!["match", "--json", "/nonexistent/result.json"], "does not exist"),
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
