//! `cmpack learn` as a user runs it: labels made from the scene teach a table that segments the
//! scene as they say, and bad inputs are clear errors with exit code 2 and no table written.

mod common;

use common::{Fixture, HEIGHT, WIDTH, read_json, scene_pixel, stderr};

fn write_labels(fixture: &Fixture, name: &str, label_of: impl Fn([u8; 3]) -> u8) {
    let labels: Vec<u8> = (0..WIDTH * HEIGHT).map(|i| label_of(scene_pixel(i % WIDTH, i / WIDTH))).collect();
    image::save_buffer(fixture.path(name), &labels, WIDTH as u32, HEIGHT as u32, image::ColorType::L8).unwrap();
}

fn scene_labels(pixel: [u8; 3]) -> u8 {
    match pixel {
        common::ORANGE => 1,
        common::BLUE => 2,
        _ => 0,
    }
}

#[test]
fn a_learned_table_segments_its_training_scene_like_the_labels() {
    let fixture = Fixture::new();
    write_labels(&fixture, "labels.png", scene_labels);
    let output = fixture.run(&[
        "learn",
        "--images",
        "scene.png",
        "--labels",
        "labels.png",
        "--colors",
        "c.col",
        "-o",
        "learned.tm",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let report = String::from_utf8(output.stdout).unwrap();
    assert!(report.contains("orange                   10 pixels"), "{report}");
    assert!(report.lines().last().unwrap() == "training_accuracy: 1.0000", "{report}");

    let segment = |table: &str| {
        let output =
            fixture.run(&["segment", "scene.png", "--thresholds", table, "--colors", "c.col", "--regions", "r.json"]);
        assert!(output.status.success(), "{}", stderr(&output));
        read_json(&fixture.path("r.json"))
    };
    assert_eq!(segment("learned.tm"), segment("t.tm"));
}

#[test]
fn directories_pair_in_name_order_and_the_options_apply() {
    let fixture = Fixture::new();
    for directory in ["images", "labels"] {
        std::fs::create_dir(fixture.path(directory)).unwrap();
    }
    for name in ["a.png", "b.png"] {
        std::fs::copy(fixture.path("scene.png"), fixture.path(&format!("images/{name}"))).unwrap();
        write_labels(&fixture, &format!("labels/{name}"), scene_labels);
    }
    std::fs::write(fixture.path("images/notes.txt"), "not an image").unwrap();
    let output = fixture.run(&[
        "learn",
        "--images",
        "images",
        "--labels",
        "labels",
        "--colors",
        "c.col",
        "--bits",
        "3,5,5",
        "--falloff",
        "0.2",
        "--confidence",
        "orange=0.6",
        "-o",
        "learned.tm",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(String::from_utf8(output.stdout).unwrap().starts_with("2 labelled images"));
    assert!(std::fs::read(fixture.path("learned.tm")).unwrap().starts_with(b"TMAP\nYUV'8\n8 32 32\n"));
}

#[test]
fn bad_learning_inputs_are_clear_errors_and_write_nothing() {
    let fixture = Fixture::new();
    write_labels(&fixture, "labels.png", scene_labels);
    write_labels(&fixture, "bad_labels.png", |pixel| if pixel == common::BLUE { 9 } else { 0 });
    image::save_buffer(fixture.path("small.png"), &[0u8; 4], 2, 2, image::ColorType::L8).unwrap();
    let cases: [(&[&str], &str); 5] = [
        (&["--images", "scene.png", "scene.png", "--labels", "labels.png"], "2 training images but 1 label images"),
        (
            &["--images", "scene.png", "--labels", "bad_labels.png"],
            "bad_labels.png: pixel (8, 4) is labelled 9, but there are only 3 classes",
        ),
        (&["--images", "scene.png", "--labels", "small.png"], "small.png: labels are 2x2, its image is 10x6"),
        (
            &["--images", "scene.png", "--labels", "labels.png", "--confidence", "purple=0.5"],
            "c.col has no class `purple`",
        ),
        (
            &["--images", "scene.png", "--labels", "labels.png", "--falloff", "1.5"],
            "'1.5' for '--falloff <F>': expected a number from 0 to 1",
        ),
    ];
    for (arguments, expected) in cases {
        let mut arguments = arguments.to_vec();
        arguments.splice(0..0, ["learn"]);
        arguments.extend(["--colors", "c.col", "-o", "out.tm"]);
        let output = fixture.run(&arguments);
        assert_eq!(output.status.code(), Some(2), "{arguments:?}");
        assert!(stderr(&output).contains(expected), "{arguments:?}: {}", stderr(&output));
        assert!(!fixture.path("out.tm").exists());
    }
}
