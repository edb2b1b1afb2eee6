//! `cmpack segment` and `cmpack bench vision` as a user runs them: on a small scene made here, with
//! a table written by the library, in every input format and on every instruction set; and every
//! kind of bad input gives one clear message, exit code 2, and no output file.

mod common;

use cmpack_vision::InstructionSet;
use common::{COLORS, Fixture, HEIGHT, WIDTH, read_json, stderr};

#[test]
fn planar_yuv_segments_into_the_scene_regions_and_pictures() {
    let fixture = Fixture::new();
    let output = fixture.run(&[
        "segment",
        "scene.yuv",
        "--size",
        "10x6",
        "--thresholds",
        "t.tm",
        "--colors",
        "c.col",
        "--regions",
        "r.json",
        "--classes",
        "classes.png",
        "--cmap",
        "cmap.png",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let regions = read_json(&fixture.path("r.json"));
    assert_eq!((regions["width"].as_u64(), regions["height"].as_u64()), (Some(10), Some(6)));
    assert_eq!(regions["runs"], 11);
    let orange = &regions["colors"][0];
    assert_eq!((orange["index"].as_u64(), orange["name"].as_str()), (Some(1), Some("orange")));
    let expected_orange = serde_json::json!([
        {"area": 6, "x1": 1, "y1": 1, "x2": 3, "y2": 2, "cx": 2.5, "cy": 2.0},
        {"area": 4, "x1": 6, "y1": 0, "x2": 7, "y2": 1, "cx": 7.0, "cy": 1.0},
    ]);
    assert_eq!(orange["regions"], expected_orange);
    assert_eq!(
        regions["colors"][1]["regions"],
        serde_json::json!([{"area": 1, "x1": 8, "y1": 4, "x2": 8, "y2": 4, "cx": 8.5, "cy": 4.5}])
    );

    let classes = image::open(fixture.path("classes.png")).unwrap().to_luma8();
    assert_eq!(classes.dimensions(), (10, 6));
    assert_eq!((classes.get_pixel(2, 1)[0], classes.get_pixel(8, 4)[0], classes.get_pixel(0, 0)[0]), (1, 2, 0));
    let cmap = image::open(fixture.path("cmap.png")).unwrap().to_rgb8();
    assert_eq!(cmap.dimensions(), (20, 6));
    assert_eq!(cmap.get_pixel(10 + 2, 1).0, [255, 128, 0], "right half is drawn in the class colours");
}

#[test]
fn every_input_format_gives_the_same_regions() {
    let fixture = Fixture::new();
    let mut documents = Vec::new();
    for (image, extra) in
        [("scene.yuv", vec!["--size", "10x6"]), ("scene.yuyv", vec!["--size", "10x6"]), ("scene.png", vec![])]
    {
        let mut arguments = vec!["segment", image, "--thresholds", "t.tm", "--colors", "c.col", "--regions", "r.json"];
        arguments.extend(extra);
        let output = fixture.run(&arguments);
        assert!(output.status.success(), "{image}: {}", stderr(&output));
        documents.push(read_json(&fixture.path("r.json")));
    }
    assert_eq!(documents[0], documents[2]);
    // YUYV shares each chroma sample between a pixel pair: the 3x2 block starts on an odd column,
    // whose chroma is its background neighbour's, so it loses that column.
    let yuyv_orange = serde_json::json!([
        {"area": 4, "x1": 6, "y1": 0, "x2": 7, "y2": 1, "cx": 7.0, "cy": 1.0},
        {"area": 4, "x1": 2, "y1": 1, "x2": 3, "y2": 2, "cx": 3.0, "cy": 2.0},
    ]);
    assert_eq!(documents[1]["colors"][0]["regions"], yuyv_orange);
}

#[test]
fn min_area_and_no_merge_change_the_list() {
    let fixture = Fixture::new();
    let output = fixture.run(&[
        "segment",
        "scene.png",
        "--thresholds",
        "t.tm",
        "--colors",
        "c.col",
        "--min-area",
        "5",
        "--regions",
        "r.json",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let regions = read_json(&fixture.path("r.json"));
    assert_eq!(regions["colors"][0]["regions"].as_array().unwrap().len(), 1);
    assert_eq!(regions["colors"][1]["regions"].as_array().unwrap().len(), 0);

    // Two orange blocks side by side merge at density 0.75 unless told not to.
    std::fs::write(fixture.path("dense.col"), COLORS.replace("1 0.75\n2", "1 0.4\n2")).unwrap();
    for (flag, expected) in [(None, 1), (Some("--no-merge"), 2)] {
        let mut arguments =
            vec!["segment", "scene.png", "--thresholds", "t.tm", "--colors", "dense.col", "--regions", "r.json"];
        arguments.extend(flag);
        assert!(fixture.run(&arguments).status.success());
        assert_eq!(read_json(&fixture.path("r.json"))["colors"][0]["regions"].as_array().unwrap().len(), expected);
    }
}

#[test]
fn bad_input_is_one_clear_message_exit_code_2_and_no_output() {
    let fixture = Fixture::new();
    std::fs::write(fixture.path("bad.col"), "0 (0 0 0) \"background\" 1 1.0\n1 (255 128) \"orange\" 1 0.75\n").unwrap();
    std::fs::write(fixture.path("short.tm"), b"TMAP\nYUV'8\n16 64 64\n\x01\x02").unwrap();
    std::fs::write(fixture.path("header.tm"), b"TMAP\nRGB8\n16 64 64\n").unwrap();
    let cases: [(&[&str], &str); 6] = [
        (&["segment", "missing.png", "--thresholds", "t.tm", "--colors", "c.col"], "missing.png: cannot read"),
        (
            &["segment", "scene.png", "--thresholds", "t.tm", "--colors", "bad.col"],
            "bad.col: line 2: display colour needs three numbers",
        ),
        (
            &["segment", "scene.png", "--thresholds", "short.tm", "--colors", "c.col"],
            "short.tm: byte 22: file ends after 2 of the 65536 cells",
        ),
        (
            &["segment", "scene.png", "--thresholds", "header.tm", "--colors", "c.col"],
            "header.tm: line 2: expected the cell order",
        ),
        (
            &["segment", "scene.yuv", "--size", "10x7", "--thresholds", "t.tm", "--colors", "c.col"],
            "scene.yuv: 180 bytes, planar YUV 10x7 needs 210",
        ),
        (
            &["segment", "scene.png", "--size", "12x6", "--thresholds", "t.tm", "--colors", "c.col"],
            "scene.png: image is 10x6, expected 12x6",
        ),
    ];
    for (arguments, expected) in cases {
        let mut arguments = arguments.to_vec();
        arguments.extend(["--regions", "out.json", "--cmap", "out.png"]);
        let output = fixture.run(&arguments);
        assert_eq!(output.status.code(), Some(2), "{arguments:?}");
        let message = stderr(&output);
        assert!(message.contains(expected), "{arguments:?}: {message}");
        assert_eq!(message.lines().count(), 1, "{message}");
        assert!(!fixture.path("out.json").exists() && !fixture.path("out.png").exists());
    }
    // The cause is said once (it was printed twice, once in the message and once as its source).
    let missing_table = fixture.run(&["segment", "scene.png", "--thresholds", "absent.tm", "--colors", "c.col"]);
    let message = stderr(&missing_table);
    assert!(message.contains("absent.tm: cannot read: "), "{message}");
    assert_eq!(message.matches("os error 2").count(), 1, "{message}");
    let raw_without_size = fixture.run(&["segment", "scene.yuv", "--thresholds", "t.tm", "--colors", "c.col"]);
    assert_eq!(raw_without_size.status.code(), Some(2));
    assert!(stderr(&raw_without_size).contains("needs its size"));
    // A negative size is a bad size, not an unknown flag.
    let negative =
        fixture.run(&["segment", "scene.yuv", "--size", "-10x6", "--thresholds", "t.tm", "--colors", "c.col"]);
    assert_eq!(negative.status.code(), Some(2));
    assert!(stderr(&negative).contains("expected a size like 176x144, found `-10x6`"), "{}", stderr(&negative));
}

#[test]
fn every_instruction_set_gives_the_same_regions_and_one_that_cannot_run_is_exit_code_2() {
    let fixture = Fixture::new();
    let segment = ["segment", "scene.png", "--thresholds", "t.tm", "--colors", "c.col", "--regions", "r.json"];
    let mut portable = None;
    for set in InstructionSet::ALL {
        let output = fixture.run(&[&segment[..], &["--instruction-set", set.name()]].concat());
        if set.is_available() {
            assert!(output.status.success(), "{set}: {}", stderr(&output));
            let regions = read_json(&fixture.path("r.json"));
            assert_eq!(portable.get_or_insert_with(|| regions.clone()), &regions, "{set}");
        } else {
            assert_eq!(output.status.code(), Some(2), "{set}");
            let message = stderr(&output);
            assert!(message.contains(&format!("cannot run the {set} instruction set")), "{message}");
        }
    }
    // The environment variable's set is checked as the option's is.
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_cmpack"))
        .current_dir(fixture.path(""))
        .args(segment)
        .env("CMPACK_INSTRUCTION_SET", "sse9")
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("CMPACK_INSTRUCTION_SET: unknown instruction set \"sse9\""),
        "{}",
        stderr(&output)
    );
}

#[test]
fn bench_vision_reports_every_stage_then_each_frames_least_time_then_frames_per_second() {
    let fixture = Fixture::new();
    let output = fixture.run(&[
        "bench",
        "vision",
        "scene.png",
        "scene.png",
        "--thresholds",
        "t.tm",
        "--colors",
        "c.col",
        "--iterations",
        "20",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = String::from_utf8(output.stdout).unwrap();
    for stage in ["classify", "encode_and_connect", "extract_regions", "sort_regions", "merge_regions", "total"] {
        assert!(text.lines().any(|line| line.starts_with(stage) && line.ends_with("us/frame")), "{stage}: {text}");
    }
    let total: f64 = stage_figure(&text, "total", "us/frame");
    let least_lines: Vec<&str> = text.lines().filter(|line| line.starts_with("least scene.png")).collect();
    assert_eq!(least_lines.len(), 2, "one least time per frame given: {text}");
    for line in least_lines {
        let least: f64 =
            line.strip_prefix("least scene.png").unwrap().trim().strip_suffix(" us").unwrap().parse().unwrap();
        assert!(least > 0.0 && least <= total, "a frame's least time lies under the mean: {line} vs {total}");
    }
    let last = text.lines().last().unwrap();
    let frames_per_second: f64 = last.strip_prefix("frames_per_second: ").unwrap().parse().unwrap();
    assert!(frames_per_second > 0.0, "{last}");
}

/// The figure on the line of `bench vision`'s output that starts with `label` and ends with `unit`.
fn stage_figure(text: &str, label: &str, unit: &str) -> f64 {
    let line = text.lines().find(|line| line.starts_with(label)).unwrap_or_else(|| panic!("{label}: {text}"));
    line[label.len()..].trim().strip_suffix(unit).unwrap().trim().parse().unwrap()
}

/// A PNG that cannot hold a YUV frame (grey, 16-bit) given where one is expected is refused with
/// a message saying what it holds, not taken as YUV silently; read as an RGB picture, it is converted.
#[test]
fn grey_and_16_bit_pngs_are_refused_as_yuv_and_read_as_rgb_when_asked() {
    let fixture = Fixture::new();
    let (width, height) = (WIDTH as u32, HEIGHT as u32);
    let grey = vec![128u8; WIDTH * HEIGHT];
    image::save_buffer(fixture.path("grey.png"), &grey, width, height, image::ColorType::L8).unwrap();
    let deep: image::ImageBuffer<image::Rgb<u16>, Vec<u16>> =
        image::ImageBuffer::from_pixel(width, height, image::Rgb([40000, 30000, 20000]));
    deep.save(fixture.path("deep.png")).unwrap();
    for (name, holds) in [("grey.png", "holds 8-bit grey"), ("deep.png", "holds 16-bit colour")] {
        let output = fixture.run(&["segment", name, "--thresholds", "t.tm", "--colors", "c.col"]);
        assert_eq!(output.status.code(), Some(2), "{name}: {}", stderr(&output));
        let message = stderr(&output);
        assert!(message.contains(name) && message.contains(holds), "{name}: {message}");
        assert!(message.contains("three 8-bit channels holding Y, U, V"), "{name}: {message}");
        let as_rgb =
            fixture.run(&["segment", name, "--input-format", "rgb", "--thresholds", "t.tm", "--colors", "c.col"]);
        assert!(as_rgb.status.success(), "{name} as rgb: {}", stderr(&as_rgb));
    }
}
