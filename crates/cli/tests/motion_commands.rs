//! The motion commands run as a user runs them: `cmpack ik`, `fk`, `walk`, `motion`, `plot gait`,
//! `bench ik`; the walk trace is checked from its CSV alone.

use std::path::Path;
use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().expect("the cmpack binary runs")
}

fn stdout(output: &Output) -> String {
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// The number after `key: ` on standard output.
fn figure(text: &str, key: &str) -> f64 {
    let line = text
        .lines()
        .find_map(|line| line.strip_prefix(&format!("{key}: ")))
        .unwrap_or_else(|| panic!("no {key} in {text}"));
    line.parse().unwrap_or_else(|_| panic!("{key}: {line}"))
}

#[test]
fn a_body_file_changes_the_joint_limits_the_ik_respects() {
    let directory = tempfile::tempdir().unwrap();
    let body = directory.path().join("stiff_knees.toml");
    std::fs::write(&body, "[legs]\nknee = { min = -0.1, max = 0.2 }\n").unwrap();
    let target = ["ik", "--leg", "lf", "--target", "0.0706,0.075,-0.1116"];
    stdout(&cmpack(&target));
    let limited = cmpack(&[&target[..], &["--body", body.to_str().unwrap()]].concat());
    assert_eq!(limited.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&limited.stderr).contains("limits"));
}

#[test]
fn ik_then_fk_returns_the_target_and_unreachable_targets_fail_with_the_reason() {
    let angles = stdout(&cmpack(&["ik", "--leg", "rh", "--target", "-0.06,-0.075,-0.11", "--near", "-0.8,0.2,1.7"]));
    let triple = ["rotator", "shoulder", "knee"].map(|key| figure(&angles, key).to_string()).join(",");
    let paw = stdout(&cmpack(&["fk", "--leg", "rh", "--angles", &triple]));
    for (key, expected) in [("x", -0.06), ("y", -0.075), ("z", -0.11)] {
        assert!((figure(&paw, key) - expected).abs() < 1e-5, "{paw}");
    }
    let unreachable = cmpack(&["ik", "--leg", "lf", "--target", "0.3,0,0"]);
    assert_eq!(unreachable.status.code(), Some(2));
    let message = String::from_utf8_lossy(&unreachable.stderr);
    assert!(message.contains("unreachable") && message.contains("reach"), "{message}");
}

/// One trace's CSV as named columns.
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Csv {
    fn read(path: &Path) -> Csv {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        let header = lines.next().unwrap().split(',').map(str::to_owned).collect();
        let rows = lines.map(|line| line.split(',').map(|value| value.parse().unwrap()).collect()).collect();
        Csv { header, rows }
    }

    fn column(&self, name: &str) -> Vec<f64> {
        let index = self.header.iter().position(|column| column == name).unwrap_or_else(|| panic!("no column {name}"));
        self.rows.iter().map(|row| row[index]).collect()
    }
}

#[test]
fn a_full_speed_trot_trace_shows_no_slip_no_paw_underground_and_the_speed_within_a_second() {
    let directory = tempfile::tempdir().unwrap();
    let trace = directory.path().join("trot.csv");
    stdout(&cmpack(&["walk", "--velocity", "0.2,0,0", "--seconds", "3", "--trace", trace.to_str().unwrap()]));
    let csv = Csv::read(&trace);
    assert_eq!(csv.header.len(), 1 + 12 + 12 + 4 + 3);
    let time = csv.column("t");
    for leg in ["lf", "rf", "lh", "rh"] {
        let (air, x, y, z) = (
            csv.column(&format!("{leg}_air")),
            csv.column(&format!("{leg}_x")),
            csv.column(&format!("{leg}_y")),
            csv.column(&format!("{leg}_z")),
        );
        let mut set_down: Option<(f64, f64)> = None;
        for frame in 0..time.len() {
            assert!(z[frame] >= -1e-6, "{leg} below the ground at {} s", time[frame]);
            if air[frame] == 1.0 {
                set_down = None;
            } else {
                let (x0, y0) = *set_down.get_or_insert((x[frame], y[frame]));
                assert!((x[frame] - x0).hypot(y[frame] - y0) < 0.002, "{leg} slips at {} s", time[frame]);
            }
        }
    }
    let body_x = csv.column("body_x");
    let reached = (1..time.len())
        .find(|&frame| (body_x[frame] - body_x[frame - 1]) / (time[frame] - time[frame - 1]) > 0.2 - 0.005);
    assert!(reached.is_some_and(|frame| time[frame] <= 1.0), "reached full speed at {reached:?}");
}

#[test]
fn a_bad_parameter_file_is_an_error_naming_file_line_and_field() {
    let directory = tempfile::tempdir().unwrap();
    let shipped = include_str!("../../motion/params/trot.toml");
    let path = directory.path().join("bad.toml");
    std::fs::write(&path, shipped.replace("period = 0.4", "period = -0.4")).unwrap();
    let output = cmpack(&["walk", "--velocity", "0.1,0,0", "--seconds", "1", "--params", path.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(2));
    let message = String::from_utf8_lossy(&output.stderr);
    let line = shipped.lines().position(|line| line.starts_with("period")).unwrap() + 1;
    assert!(message.contains(&format!("bad.toml:{line}: period: must be a positive number")), "{message}");
}

#[test]
fn a_kick_plays_through_the_state_machine_and_traces_the_same_columns() {
    let directory = tempfile::tempdir().unwrap();
    let trace = directory.path().join("kick.csv");
    let report = stdout(&cmpack(&["motion", "head_kick", "--trace", trace.to_str().unwrap()]));
    assert!(figure(&report, "frames") > 100.0, "{report}");
    let csv = Csv::read(&trace);
    assert_eq!(csv.header.len(), 1 + 12 + 12 + 4 + 3);
    assert!(csv.header[0] == "t" && csv.header.last().unwrap() == "body_theta");
    let missing = cmpack(&["motion", "no_such_kick"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("forward_kick, side_kick_left"));
}

#[test]
fn plot_gait_writes_a_png_and_an_svg() {
    let directory = tempfile::tempdir().unwrap();
    for name in ["gait.png", "gait.svg"] {
        let path = directory.path().join(name);
        stdout(&cmpack(&["plot", "gait", "--params", "crawl", "-o", path.to_str().unwrap()]));
        assert!(std::fs::metadata(&path).unwrap().len() > 1000, "{name}");
    }
    let unknown = cmpack(&["plot", "gait", "-o", directory.path().join("gait.gif").to_str().unwrap()]);
    assert_eq!(unknown.status.code(), Some(2));
}

#[test]
fn bench_ik_prints_the_rate() {
    let report = stdout(&cmpack(&["bench", "ik", "--seconds", "0.2"]));
    assert!(figure(&report, "solutions_per_second") > 0.0, "{report}");
}

#[test]
fn walk_durations_out_of_range_are_refused_at_once_negative_ones_included() {
    for seconds in ["-1", "0", "1e12", "nan"] {
        let started = std::time::Instant::now();
        let output = cmpack(&["walk", "--velocity", "0.2,0,0", "--seconds", seconds]);
        assert_eq!(output.status.code(), Some(2), "--seconds {seconds}");
        let message = String::from_utf8_lossy(&output.stderr);
        assert!(message.contains("expected a number more than 0 and at most 3600"), "--seconds {seconds}: {message}");
        assert!(started.elapsed().as_secs() < 10, "--seconds {seconds} ran before it was refused");
    }
}

#[test]
fn a_pace_reaches_its_velocity_over_whole_gait_cycles_and_no_figure_reads_minus_zero() {
    let report = stdout(&cmpack(&["walk", "--params", "pace", "--velocity", "0.2,0,0", "--seconds", "3"]));
    let reached = figure(&report, "time_to_velocity_s");
    assert!(reached > 0.0 && reached < 2.0, "{report}");
    assert!(!report.contains("-0.0000"), "{report}");
}

#[test]
fn a_long_turn_reports_its_whole_turn_beside_the_wrapped_heading() {
    let report = stdout(&cmpack(&["walk", "--velocity", "0,0,2", "--seconds", "5"]));
    let turned = figure(&report, "total_turn_rad");
    let line = report.lines().find_map(|line| line.strip_prefix("final_body_pose: ")).expect("a final pose");
    let heading: f64 = line.rsplit(',').next().unwrap().parse().unwrap();
    assert!(turned > 2.0 * std::f64::consts::PI, "{report}");
    assert!(heading.abs() <= std::f64::consts::PI, "{report}");
    let wrapped = wrapped_to_half_turn(turned);
    assert!((wrapped - heading).abs() < 1e-3, "the heading is the turn wrapped: {turned} -> {heading}");
}

/// `angle` wrapped to -pi..pi.
fn wrapped_to_half_turn(angle: f64) -> f64 {
    let turn = std::f64::consts::TAU;
    angle - turn * (angle / turn).round()
}
