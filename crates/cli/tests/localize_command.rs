//! `cmpack localize` end to end: a log of a robot walking an arc while seeing the landmarks in
//! front of it, made here from the default field; both filters end near the truth from an unknown
//! start, one estimate line per input line; bad input is exit code 2 with the line, and no output.

use std::fmt::Write;
use std::process::{Command, Output};

use cmpack_field::Field;

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

fn wrap(angle: f64) -> f64 {
    angle.sin().atan2(angle.cos())
}

/// The log's text, its line count and the true final pose.
fn walking_log() -> (String, usize, [f64; 3]) {
    let landmarks = Field::default().landmarks();
    let (mut x, mut y, mut theta): (f64, f64, f64) = (-1.0, 0.2, 0.3);
    let mut text = String::new();
    for frame in 1..=250 {
        let t = f64::from(frame) * 0.04;
        x += 0.004 * theta.cos();
        y += 0.004 * theta.sin();
        theta += 0.01;
        writeln!(text, "{{\"t\": {t}, \"odometry\": [0.004, 0, 0.01]}}").unwrap();
        let pan = 1.2 * (f64::from(frame) * 0.1).sin();
        let seen: Vec<String> = landmarks
            .iter()
            .filter_map(|landmark| {
                let bearing = wrap((landmark.y - y).atan2(landmark.x - x) - theta);
                let range = (landmark.x - x).hypot(landmark.y - y);
                ((bearing - pan).abs() < 0.5)
                    .then(|| format!("{{\"name\": \"{}\", \"range\": {range}, \"bearing\": {bearing}}}", landmark.name))
            })
            .collect();
        writeln!(text, "{{\"t\": {t}, \"landmarks\": [{}]}}", seen.join(", ")).unwrap();
    }
    (text, 500, [x, y, wrap(theta)])
}

#[test]
fn both_filters_follow_the_walk_from_an_unknown_start() {
    let directory = tempfile::tempdir().unwrap();
    let (log, lines, [x, y, theta]) = walking_log();
    let input = directory.path().join("obs.jsonl");
    std::fs::write(&input, log).unwrap();
    for filter in ["pcbl", "particles"] {
        let output_path = directory.path().join(format!("{filter}.jsonl"));
        let output = cmpack(&[
            "localize",
            "--input",
            input.to_str().unwrap(),
            "--filter",
            filter,
            "-o",
            output_path.to_str().unwrap(),
        ]);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let text = std::fs::read_to_string(&output_path).unwrap();
        assert_eq!(text.lines().count(), lines);
        let last: serde_json::Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
        let (ex, ey, etheta) =
            (last["x"].as_f64().unwrap(), last["y"].as_f64().unwrap(), last["theta"].as_f64().unwrap());
        assert!((ex - x).hypot(ey - y) < 0.05 && wrap(etheta - theta).abs() < 0.05, "{filter}: {last}");
        assert!(last["cov"][0][1] == last["cov"][1][0] && last["theta_var"].as_f64().unwrap() > 0.0);
    }
}

#[test]
fn bad_lines_are_exit_code_2_with_the_line_number_and_no_output() {
    let directory = tempfile::tempdir().unwrap();
    let input = directory.path().join("obs.jsonl");
    let output_path = directory.path().join("est.jsonl");
    for (text, expected) in [
        (
            "{\"t\": 0, \"odometry\": [0, 0, 0]}\n{\"t\": 1, \"landmarks\": [{\"name\": \"moon\", \"bearing\": 0}]}\n",
            "obs.jsonl:2",
        ),
        ("{\"t\": 0, \"odometry\": [0, 0, 0]}\n{\"t\": -1, \"odometry\": [0, 0, 0]}\n", "time order"),
    ] {
        std::fs::write(&input, text).unwrap();
        let output = cmpack(&["localize", "--input", input.to_str().unwrap(), "-o", output_path.to_str().unwrap()]);
        let message = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{message}");
        assert!(message.contains(expected), "{message}");
        assert!(!output_path.exists());
    }
    let output = cmpack(&["localize", "--input", "/nonexistent/obs.jsonl", "-o", output_path.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&output.stderr).contains("/nonexistent/obs.jsonl: cannot read"));
    std::fs::write(&input, "{\"t\": 0, \"odometry\": [0, 0, 0]}\n").unwrap();
    let (input, output) = (input.to_str().unwrap(), output_path.to_str().unwrap());
    for (arguments, expected) in [
        (vec!["localize", "--input", input, "--start", "10,10,0", "-o", output], "not on the carpet"),
        (vec!["localize", "--input", input, "--particles", "50", "-o", output], "particle filter only"),
        (vec!["localize", "--input", input, "-o", input], "is the input log"),
        (vec!["localize", "--input", input, "-o", "/nonexistent/est.jsonl"], "does not exist"),
    ] {
        let result = cmpack(&arguments);
        let message = String::from_utf8_lossy(&result.stderr);
        assert_eq!(result.status.code(), Some(2), "{arguments:?}: {message}");
        assert!(message.contains(expected), "{arguments:?}: {message}");
    }
    assert!(!output_path.exists());
    assert_eq!(
        std::fs::read_to_string(input).unwrap(),
        "{\"t\": 0, \"odometry\": [0, 0, 0]}\n",
        "the log is untouched"
    );
}
