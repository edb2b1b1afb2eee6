//! `cmpack sonar` end to end on a frame made by `cmpack render` facing a wall 0.6 m ahead: the JSON
//! lines find the wall there and the drawing is the image scaled up; bad input gives exit code 2,
//! a message naming the problem, and no output file.

use std::path::PathBuf;
use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn shipped(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../config/vision").join(name);
    path.to_str().unwrap().to_owned()
}

/// Renders the robot 0.6 m from the left side wall, facing it, head tilted down 0.5 rad, into `view.yuv`.
fn render_facing_the_wall(directory: &tempfile::TempDir) -> String {
    let yuv = directory.path().join("view.yuv").to_str().unwrap().to_owned();
    let output =
        cmpack(&["render", "--pose", "0.67,0.85,90deg", "--head", "-0.5,0,0", "-o", "/dev/null", "--yuv", &yuv]);
    assert!(output.status.success(), "{}", stderr(&output));
    yuv
}

fn sonar(image: &str, extra: &[&str]) -> Output {
    let (thresholds, colors) = (shipped("rendered.tm"), shipped("rendered.col"));
    let mut arguments = vec!["sonar", image, "--size", "176x144", "--thresholds", &thresholds, "--colors", &colors];
    arguments.extend_from_slice(extra);
    cmpack(&arguments)
}

#[test]
fn finds_the_wall_ahead_on_every_line_and_draws_the_lines() {
    let directory = tempfile::tempdir().unwrap();
    let image = render_facing_the_wall(&directory);
    let json = directory.path().join("sonar.json").to_str().unwrap().to_owned();
    let drawing = directory.path().join("sonar.png").to_str().unwrap().to_owned();
    let output = sonar(&image, &["--head", "-0.5,0,0", "-o", &json, "--draw", &drawing, "--draw-scale", "2"]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(String::from_utf8_lossy(&output.stdout).contains("+0 deg: visible"));
    let document: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let lines = document["lines"].as_array().unwrap();
    assert!(lines.len() >= 9, "{}", lines.len());
    for line in lines {
        let angle = line["angle"].as_f64().unwrap();
        let wall = line["objects"].as_array().unwrap().iter().find(|object| object["kind"] == "wall").unwrap();
        let expected = 0.6 / angle.cos();
        let error = (wall["distance"].as_f64().unwrap() - expected) / expected;
        assert!(error.abs() < 0.1, "line at {angle} rad: {wall}");
    }
    assert!((document["head_tilt"].as_f64().unwrap() + 0.5).abs() < 1e-12);
    let picture = image::open(&drawing).unwrap();
    assert_eq!((picture.width(), picture.height()), (352, 288));
}

#[test]
fn bad_head_angles_image_sizes_and_parameter_files_exit_2_naming_the_problem() {
    let directory = tempfile::tempdir().unwrap();
    let image = render_facing_the_wall(&directory);
    let json = directory.path().join("sonar.json");
    let json_text = json.to_str().unwrap();
    let output = sonar(&image, &["--head", "0,2.0,0", "-o", json_text]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("head pan"), "{}", stderr(&output));

    let small = directory.path().join("small.yuv");
    std::fs::write(&small, vec![128u8; 3 * 88 * 72]).unwrap();
    let (thresholds, colors) = (shipped("rendered.tm"), shipped("rendered.col"));
    let output = cmpack(&[
        "sonar",
        small.to_str().unwrap(),
        "--size",
        "88x72",
        "--thresholds",
        &thresholds,
        "--colors",
        &colors,
        "--head",
        "0,0,0",
        "-o",
        json_text,
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("88x72"), "{}", stderr(&output));

    let parameters = directory.path().join("sonar.toml");
    std::fs::write(&parameters, "line_spacing = 0.1\n").unwrap();
    let output =
        sonar(&image, &["--head", "0,0,0", "--sonar-parameters", parameters.to_str().unwrap(), "-o", json_text]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("sonar.toml:1: line_spacing"), "{}", stderr(&output));
    assert!(!json.exists());
}
