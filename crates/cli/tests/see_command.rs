//! `cmpack see` end to end on a rendered frame: the percepts it writes match the scene, the drawing
//! is the enlarged frame, and bad input exits 2 with a clear message and no output file.

use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Renders the view from the centre spot towards the yellow goal, with the ball 0.6 m ahead; returns the frame's path.
fn rendered_frame(directory: &std::path::Path) -> String {
    let frame = directory.join("view.yuv").to_str().unwrap().to_owned();
    let output =
        cmpack(&["render", "--pose", "0,0,0", "--ball", "0.6,0.1", "--seed", "3", "-o", "/dev/null", "--yuv", &frame]);
    assert!(output.status.success(), "{}", stderr(&output));
    frame
}

/// The ball of [`rendered_frame`]'s view, 0.6 m ahead and 0.1 m left, is found there.
fn assert_the_ball_is_where_rendered(ball: &serde_json::Value) {
    let truth_distance = 0.6f64.hypot(0.1);
    assert!((ball["distance"].as_f64().unwrap() - truth_distance).abs() < 0.05 * truth_distance, "{ball}");
    assert!((ball["bearing"].as_f64().unwrap() - 0.1f64.atan2(0.6)).abs() < 2f64.to_radians(), "{ball}");
}

#[test]
fn the_ball_and_the_goal_ahead_are_found_where_they_are() {
    let directory = tempfile::tempdir().unwrap();
    let frame = rendered_frame(directory.path());
    let percepts = directory.path().join("percepts.json");
    let drawing = directory.path().join("drawing.png");
    // The head `render` gives by default: level, its tilt undoing the default stance's pitch.
    let level_head = format!("{},0,0", cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE);
    let output = cmpack(&[
        "see",
        &frame,
        "--size",
        "176x144",
        "--head",
        &level_head,
        "-o",
        percepts.to_str().unwrap(),
        "--draw",
        drawing.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&percepts).unwrap()).unwrap();
    assert_the_ball_is_where_rendered(&json["ball"]);
    assert!(json["ball"]["confidence"].as_f64().unwrap() > 0.5);
    let goal = &json["goals"][0];
    assert_eq!(goal["color"], "yellow");
    for (edge, y) in [("left_edge", 0.3f64), ("right_edge", -0.3)] {
        let bearing = goal[edge]["bearing"].as_f64().unwrap();
        assert!((bearing - y.atan2(2.2)).abs() < 1f64.to_radians(), "{edge}: {bearing}");
    }
    assert!(json["markers"].as_array().unwrap().is_empty(), "no marker is in view");
    let picture = image::open(&drawing).unwrap();
    assert_eq!((picture.width(), picture.height()), (3 * 176, 3 * 144));
}

#[test]
fn bad_input_exits_2_naming_the_problem_and_writes_nothing() {
    let directory = tempfile::tempdir().unwrap();
    let frame = rendered_frame(directory.path());
    let percepts = directory.path().join("percepts.json");
    let run = |extra: &[&str]| {
        let mut arguments = vec!["see", frame.as_str(), "-o", percepts.to_str().unwrap()];
        arguments.extend_from_slice(extra);
        cmpack(&arguments)
    };
    let output = run(&["--size", "176x144", "--head", "2,0,0"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("head tilt"), "{}", stderr(&output));
    let output = run(&["--size", "88x432", "--head", "0,0,0"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("88x432"), "{}", stderr(&output));
    let colors = directory.path().join("c.col");
    std::fs::write(&colors, "0 (0 0 0) \"background\" 1 1.0\n1 (255 0 0) \"pink\" 1 1.0\n").unwrap();
    let output =
        run(&["--size", "176x144", "--head", "0,0,0", "--thresholds", &frame, "--colors", colors.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("\"orange\""), "{}", stderr(&output));
    assert!(!percepts.exists());
}

#[test]
fn the_halfway_marker_on_the_left_wall_is_identified_and_located() {
    let directory = tempfile::tempdir().unwrap();
    let frame = directory.path().join("marker.yuv");
    let frame = frame.to_str().unwrap();
    let render = cmpack(&[
        "render",
        "--pose",
        "0.1,-0.2,85deg",
        "--head",
        "5deg,0,0",
        "--seed",
        "2",
        "-o",
        "/dev/null",
        "--yuv",
        frame,
    ]);
    assert!(render.status.success(), "{}", stderr(&render));
    let percepts = directory.path().join("percepts.json");
    let output = cmpack(&["see", frame, "--size", "176x144", "--head", "5deg,0,0", "-o", percepts.to_str().unwrap()]);
    assert!(output.status.success(), "{}", stderr(&output));
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&percepts).unwrap()).unwrap();
    let marker = &json["markers"][0];
    assert_eq!((marker["id"].as_str(), marker["marker"].as_str()), (Some("pink/green"), Some("halfway-left")));
    // The marker's axis stands at (0, 1.5) in the field: from (0.1, -0.2) facing 85 deg, 1.70 m at about 8.4 deg.
    let (dx, dy) = (0.0f64 - 0.1, 1.5f64 + 0.2);
    let heading = 85f64.to_radians();
    let true_bearing = dy.atan2(dx) - heading;
    let true_distance = dx.hypot(dy);
    assert!((marker["bearing"].as_f64().unwrap() - true_bearing).abs() < 2f64.to_radians(), "{marker}");
    assert!((marker["distance"].as_f64().unwrap() - true_distance).abs() < 0.05 * true_distance, "{marker}");
}

#[test]
fn the_picture_render_writes_is_read_back_as_the_picture_it_is() {
    let directory = tempfile::tempdir().unwrap();
    let picture = directory.path().join("view.png");
    let picture = picture.to_str().unwrap();
    let render = cmpack(&["render", "--pose", "0,0,0", "--ball", "0.6,0.1", "--seed", "3", "-o", picture]);
    assert!(render.status.success(), "{}", stderr(&render));
    let percepts = directory.path().join("percepts.json");
    let level_head = format!("{},0,0", cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE);
    let output = cmpack(&["see", picture, "--head", &level_head, "-o", percepts.to_str().unwrap()]);
    assert!(output.status.success(), "{}", stderr(&output));
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&percepts).unwrap()).unwrap();
    assert_the_ball_is_where_rendered(&json["ball"]);
    assert_eq!(json["goals"][0]["color"], "yellow", "{json}");
}
