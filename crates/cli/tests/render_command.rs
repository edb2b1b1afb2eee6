//! `cmpack render` end to end: the files it writes, and exit code 2 with a clear message on bad input.

use std::path::Path;
use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn writes_the_picture_planes_labels_and_truth() {
    let directory = tempfile::tempdir().unwrap();
    let path = |name: &str| directory.path().join(name).to_str().unwrap().to_owned();
    let output = cmpack(&[
        "render",
        "--pose",
        "-1,0.2,-10deg",
        "--head",
        "-20deg,0.1,0",
        "--ball",
        "-0.4,0.1",
        "--robot",
        "blue:0.5,0,3",
        "--seed",
        "4",
        "-o",
        &path("view.png"),
        "--yuv",
        &path("view.yuv"),
        "--labels",
        &path("labels.png"),
        "--truth",
        &path("truth.json"),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let picture = image::open(path("view.png")).unwrap();
    assert_eq!((picture.width(), picture.height()), (176, 144));
    assert_eq!(std::fs::read(path("view.yuv")).unwrap().len(), 3 * 176 * 144);
    let labels = image::open(path("labels.png")).unwrap().into_luma8();
    assert!(labels.pixels().all(|pixel| pixel.0[0] <= 8));
    let truth: serde_json::Value = serde_json::from_slice(&std::fs::read(path("truth.json")).unwrap()).unwrap();
    let ball = truth["objects"].as_array().unwrap().iter().find(|object| object["name"] == "ball").unwrap();
    assert_eq!(ball["class"], "orange");
    let orange_labels = labels.pixels().filter(|pixel| pixel.0[0] == 1).count() as u64;
    assert_eq!(ball["pixel_count"].as_u64().unwrap(), orange_labels);
    assert_eq!(truth["camera"]["intrinsics"]["width"], 176);
    assert!((truth["camera"]["head_tilt"].as_f64().unwrap() + 20f64.to_radians()).abs() < 1e-12);
}

#[test]
fn the_same_seed_gives_the_same_bytes_and_clean_differs() {
    let directory = tempfile::tempdir().unwrap();
    let render = |name: &str, extra: &[&str]| {
        let file = directory.path().join(name);
        let mut arguments = vec!["render", "--pose", "0,0,0", "-o", "/dev/null", "--yuv", file.to_str().unwrap()];
        arguments.extend_from_slice(extra);
        assert!(cmpack(&arguments).status.success());
        std::fs::read(file).unwrap()
    };
    assert_eq!(render("a.yuv", &["--seed", "9"]), render("b.yuv", &["--seed", "9"]));
    assert_ne!(render("c.yuv", &["--seed", "9"]), render("d.yuv", &["--clean"]));
}

fn fails_naming(arguments: &[&str], expected: &[&str]) {
    let output = cmpack(arguments);
    assert_eq!(output.status.code(), Some(2), "{arguments:?}");
    let message = stderr(&output);
    for part in expected {
        assert!(message.contains(part), "{arguments:?}: `{message}` does not name `{part}`");
    }
}

#[test]
fn bad_input_exits_with_2_naming_the_value() {
    // A writable place, so that the inputs are what fails (outputs are checked first).
    let directory = tempfile::tempdir().unwrap();
    let never = directory.path().join("never.png");
    let out = never.to_str().unwrap();
    fails_naming(&["render", "--pose", "3,0,0", "-o", out], &["viewer pose", "(3, 0)", "off the field"]);
    fails_naming(&["render", "--pose", "0,0,0", "--ball", "0,2", "-o", out], &["ball", "off the field"]);
    fails_naming(&["render", "--pose", "0,0,0", "--head", "60deg,0,0", "-o", out], &["head tilt", "60.0 deg"]);
    fails_naming(&["render", "--pose", "0,0", "-o", out], &["X,Y,THETA"]);
    fails_naming(&["render", "--pose", "0,0,0", "--robot", "green:1,0,0", "-o", out], &["green"]);
    fails_naming(&["render", "--pose", "0,0,0", "--body-height", "-0.1", "-o", out], &["body height"]);
    assert!(!never.exists(), "no picture is written on error");
}

#[test]
fn a_field_file_that_does_not_parse_is_named_with_its_line() {
    let directory = tempfile::tempdir().unwrap();
    let field = directory.path().join("field.toml");
    std::fs::write(&field, "[carpet]\nlength = 4.4\nwidht = 2.9\n").unwrap();
    let target = directory.path().join("view.png");
    let arguments = ["render", "--pose", "0,0,0", "--field", field.to_str().unwrap(), "-o", target.to_str().unwrap()];
    fails_naming(&arguments, &["field.toml", "line 3", "widht"]);
    assert!(!Path::new(&target).exists(), "no picture is written on error");
}

#[test]
fn cmpack_segment_with_the_shipped_table_finds_the_rendered_ball_and_goal_at_their_truth_boxes() {
    let directory = tempfile::tempdir().unwrap();
    let path = |name: &str| directory.path().join(name).to_str().unwrap().to_owned();
    let config = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/vision");
    let yuv_path = path("v.yuv");
    for (extra, tolerance) in [(Some("--clean"), 1), (None, 2)] {
        let mut arguments = vec![
            "render",
            "--pose",
            "0.6,0.3,-0.1",
            "--ball",
            "1.2,0.1",
            "-o",
            "/dev/null",
            "--yuv",
            yuv_path.as_str(),
        ];
        let truth_path = path("truth.json");
        arguments.extend(["--truth", truth_path.as_str()]);
        arguments.extend(extra);
        let output = cmpack(&arguments);
        assert!(output.status.success(), "{}", stderr(&output));
        let (tm, col) = (config.join("rendered.tm"), config.join("rendered.col"));
        let regions_path = path("regions.json");
        let output = cmpack(&[
            "segment",
            &path("v.yuv"),
            "--size",
            "176x144",
            "--thresholds",
            tm.to_str().unwrap(),
            "--colors",
            col.to_str().unwrap(),
            "--regions",
            &regions_path,
        ]);
        assert!(output.status.success(), "{}", stderr(&output));
        let truth: serde_json::Value = serde_json::from_slice(&std::fs::read(&truth_path).unwrap()).unwrap();
        let regions: serde_json::Value = serde_json::from_slice(&std::fs::read(&regions_path).unwrap()).unwrap();
        for name in ["ball", "attacked goal"] {
            let object = truth["objects"].as_array().unwrap().iter().find(|object| object["name"] == name).unwrap();
            let class = object["class"].as_str().unwrap();
            let largest = &regions["colors"].as_array().unwrap().iter().find(|colour| colour["name"] == class).unwrap()
                ["regions"][0];
            let found = ["x1", "y1", "x2", "y2"].map(|key| largest[key].as_i64().unwrap());
            let expected: Vec<i64> =
                object["pixel_box"].as_array().unwrap().iter().map(|v| v.as_i64().unwrap()).collect();
            for (found, expected) in found.iter().zip(&expected) {
                assert!(
                    (found - expected).abs() <= tolerance,
                    "{name} {extra:?}: region {found:?} vs truth {expected:?}"
                );
            }
        }
    }
}
