//! The visual sonar on rendered frames, segmented with the shipped table (`config/vision/rendered.tm`
//! and `.col`), noise, vignetting and shading on: facing a wall at known distances from 0.2 m to
//! 1.5 m, every line that meets the wall finds it within 10% of its true distance along the line; the
//! halfway line is a stripe at its distance, not a wall; the
//! ball, the robots and the goals are found on the lines that cross them (as the label image says),
//! at the distance where they meet the carpet, and on no line that does not cross them.

mod common;

use std::path::PathBuf;

use cmpack_aibo::{BodyPosture, CameraModel, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2, Point3};
use cmpack_sim::render::{CameraEffects, ObjectKind, RenderedView, RobotPlacement, Scene, Team};
use cmpack_vision::sonar::{LineRun, SonarLine, SonarObjectKind, SonarParameters, VisualSonar, trace_line};
use cmpack_vision::{ColorClasses, ColorSegmenter, Segmentation, SegmenterOptions, ThresholdTable};

/// Largest relative error of a sonar distance the issue allows.
const RELATIVE_TOLERANCE: f64 = 0.10;

fn shipped_segmenter() -> ColorSegmenter {
    let directory = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../config/vision");
    let table = ThresholdTable::read_tm(&directory.join("rendered.tm")).unwrap();
    let classes = ColorClasses::read_col(&directory.join("rendered.col")).unwrap();
    ColorSegmenter::new(table, classes, SegmenterOptions::default())
}

/// The sonar lines of `scene` rendered with the default camera effects.
fn sonar_lines(scene: &Scene, seed: u64) -> (RenderedView, Vec<SonarLine>) {
    let view = common::render(scene, CameraEffects::default(), seed);
    let segmenter = shipped_segmenter();
    let mut segmentation = Segmentation::new();
    segmenter.segment(&view.frame.to_yuv_image().unwrap(), &mut segmentation);
    let mut sonar = VisualSonar::new(SonarParameters::default(), segmenter.classes()).unwrap();
    let lines = sonar.observe(&view.camera, &segmentation).to_vec();
    (view, lines)
}

/// The head tilt, in 0.05 rad steps, that puts the ground point `distance` ahead nearest row 100.
fn tilt_seeing_ground_at(distance: f64) -> f64 {
    let geometry = HeadGeometry::default();
    let posture = BodyPosture::default();
    let row_of = |tilt: f64| {
        let head = HeadAngles::new(tilt, 0.0, 0.0, &geometry).unwrap();
        let camera = CameraModel::new(&geometry, &posture, &head);
        camera.project(&Point3::new(distance, 0.0, 0.0)).map_or(f64::INFINITY, |point| (point.y - 100.0).abs())
    };
    (-24..=6).map(|step| f64::from(step) * 0.05).min_by(|a, b| row_of(*a).total_cmp(&row_of(*b))).unwrap()
}

#[test]
fn facing_a_wall_every_line_that_meets_it_finds_it_within_ten_percent() {
    let field = Field::default();
    let wall_y = field.carpet.width / 2.0;
    for (seed, distance) in [0.2, 0.3, 0.5, 0.75, 1.0, 1.25, 1.5].into_iter().enumerate() {
        let pose = Isometry2::new(0.67, wall_y - distance, std::f64::consts::FRAC_PI_2);
        let scene = common::scene(field.clone(), pose, [tilt_seeing_ground_at(distance), 0.0, 0.0], None, vec![]);
        let (_, lines) = sonar_lines(&scene, seed as u64);
        let mut errors = Vec::new();
        for line in &lines {
            let along_line = distance / line.line.angle_in_robot.cos();
            if line.objects.visible_end < along_line * 1.05 {
                continue;
            }
            let wall = line.objects.find(SonarObjectKind::Wall);
            let found = wall.unwrap_or_else(|| panic!("{distance} m: no wall on line {:?}", line.objects)).distance;
            errors.push((found - along_line) / along_line);
        }
        let worst = errors.iter().fold(0.0f64, |worst, error| worst.max(error.abs()));
        let mean = errors.iter().sum::<f64>() / errors.len() as f64;
        println!(
            "wall at {distance:.2} m: {} lines, mean error {:+.1}%, worst {:.1}%",
            errors.len(),
            mean * 100.0,
            worst * 100.0
        );
        assert!(errors.len() >= 9, "{distance} m: only {} lines meet the wall", errors.len());
        assert!(worst <= RELATIVE_TOLERANCE, "{distance} m: worst error {:.1}%", worst * 100.0);
    }
}

#[test]
fn the_halfway_line_is_a_stripe_and_not_a_wall() {
    for (seed, distance) in [0.3, 0.6, 0.9].into_iter().enumerate() {
        let pose = Isometry2::new(-distance, 0.6, 0.0);
        let scene = common::scene(Field::default(), pose, [tilt_seeing_ground_at(distance), 0.0, 0.0], None, vec![]);
        let (_, lines) = sonar_lines(&scene, 20 + seed as u64);
        let mut checked = 0;
        for line in &lines {
            let along_line = distance / line.line.angle_in_robot.cos();
            if line.objects.visible_start > along_line * 0.95 || line.objects.visible_end < along_line * 1.1 {
                continue;
            }
            let stripe = line.objects.find(SonarObjectKind::Stripe);
            let found = stripe.unwrap_or_else(|| panic!("{distance} m: no stripe on {:?}", line.objects)).distance;
            assert!(((found - along_line) / along_line).abs() <= RELATIVE_TOLERANCE, "{distance} m: stripe at {found}");
            let wall = line.objects.find(SonarObjectKind::Wall).map_or(f64::INFINITY, |wall| wall.distance);
            assert!(wall > 1.5, "{distance} m: a wall at {wall} m on {:?}", line.objects);
            checked += 1;
        }
        assert!(checked >= 9, "{distance} m: only {checked} lines cross the halfway line");
    }
}

/// What the label image shows along a line, coded per pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
enum Truth {
    Other = 0,
    Carpet,
    Line,
    Ball,
    RedUniform,
    RedBody,
    BlueUniform,
    BlueBody,
    Goal,
}

fn truth_map(view: &RenderedView, robots: &[RobotPlacement]) -> Vec<u8> {
    let team = |robot: usize| robots[robot].team;
    view.labels
        .objects
        .iter()
        .map(|&id| {
            let code = match view.objects.get(id).map(|object| &object.kind) {
                Some(ObjectKind::Carpet) => Truth::Carpet,
                Some(ObjectKind::Lines) => Truth::Line,
                Some(ObjectKind::Ball) => Truth::Ball,
                Some(ObjectKind::Goal { .. }) => Truth::Goal,
                Some(ObjectKind::RobotUniform { robot }) if team(*robot) == Team::Red => Truth::RedUniform,
                Some(ObjectKind::RobotUniform { .. }) => Truth::BlueUniform,
                Some(ObjectKind::RobotBody { robot }) if team(*robot) == Team::Red => Truth::RedBody,
                Some(ObjectKind::RobotBody { .. }) => Truth::BlueBody,
                _ => Truth::Other,
            };
            code as u8
        })
        .collect()
}

/// Runs this many samples long or longer count as the line crossing the object.
const CROSSING_SAMPLES: u32 = 3;

/// Where the line, as the labels show it, first crosses any of `codes`: the range where the block of
/// non-floor runs holding that crossing meets the floor, or `None` when it does not cross them.
fn truth_contact(runs: &[LineRun], codes: &[Truth]) -> Option<f64> {
    let mut block_start = None;
    for run in runs {
        let floor = run.class == Truth::Carpet as u8 || run.class == Truth::Line as u8;
        if floor {
            block_start = None;
            continue;
        }
        let start = *block_start.get_or_insert(run.near_range);
        if codes.iter().any(|&code| code as u8 == run.class) && run.samples >= CROSSING_SAMPLES {
            return Some(start);
        }
    }
    None
}

fn check_found(line: &SonarLine, kind: SonarObjectKind, truth: Option<f64>, what: &str) {
    let found = line.objects.find(kind).map(|object| object.distance);
    let angle = line.line.angle_in_robot.to_degrees();
    match (truth, found) {
        (Some(truth), Some(found)) => {
            let error = (found - truth) / truth;
            println!(
                "{what}: line {angle:+.0} deg, {kind:?} at {found:.3} m, labels {truth:.3} m ({:+.1}%)",
                error * 100.0
            );
            assert!(error.abs() <= RELATIVE_TOLERANCE, "{what}: line {angle} deg: {kind:?} at {found}, truth {truth}");
        }
        (Some(truth), None) => panic!("{what}: line {angle} deg crosses a {kind:?} at {truth} m, not found"),
        (None, Some(found)) => {
            panic!("{what}: line {angle} deg finds a {kind:?} at {found} m, the labels show none: {:?}", line.objects)
        }
        (None, None) => {}
    }
}

#[test]
fn the_ball_robots_and_goals_are_found_on_the_lines_that_cross_them() {
    let robots = vec![
        RobotPlacement { team: Team::Red, robot_to_field: Isometry2::new(0.95, -0.3, std::f64::consts::FRAC_PI_2) },
        RobotPlacement { team: Team::Blue, robot_to_field: Isometry2::new(1.4, 0.45, 3.0) },
    ];
    let views = [
        ("ball, robots, yellow goal", Isometry2::new(0.0, 0.0, 0.0), [-0.3, 0.0, 0.0], Some(Point2::new(0.5, 0.12))),
        ("cyan goal", Isometry2::new(-1.2, 0.2, 3.0), [-0.1, 0.0, 0.0], Some(Point2::new(-1.6, 0.3))),
    ];
    let mut crossings = [0usize; 4];
    for (seed, (what, pose, head, ball)) in views.into_iter().enumerate() {
        let scene = common::scene(Field::default(), pose, head, ball, robots.clone());
        let (view, lines) = sonar_lines(&scene, 10 + seed as u64);
        let map = truth_map(&view, &robots);
        let (width, height) = (view.labels.width as usize, view.labels.height as usize);
        let mut runs = Vec::new();
        for line in &lines {
            trace_line(&line.line, &map, width, height, &mut runs);
            let goal_after_carpet = runs.windows(2).find_map(|pair| {
                let follows_floor = pair[0].class == Truth::Carpet as u8 || pair[0].class == Truth::Line as u8;
                (follows_floor && pair[1].class == Truth::Goal as u8 && pair[1].samples >= CROSSING_SAMPLES)
                    .then_some(pair[1].near_range)
            });
            let goal_kind = if pose.x() > 0.0 || pose.theta().abs() < 1.0 {
                SonarObjectKind::YellowGoal
            } else {
                SonarObjectKind::CyanGoal
            };
            let checks = [
                (SonarObjectKind::Ball, truth_contact(&runs, &[Truth::Ball])),
                (SonarObjectKind::RedRobot, truth_contact(&runs, &[Truth::RedUniform])),
                (SonarObjectKind::BlueRobot, truth_contact(&runs, &[Truth::BlueUniform])),
                (goal_kind, goal_after_carpet),
            ];
            for (count, (kind, truth)) in crossings.iter_mut().zip(checks) {
                *count += usize::from(truth.is_some());
                check_found(line, kind, truth, what);
            }
            // A stripe only where the labels show a painted line.
            if let Some(stripe) = line.objects.find(SonarObjectKind::Stripe) {
                let on_a_line = runs.iter().any(|run| {
                    run.class == Truth::Line as u8 && (run.near_range - stripe.distance).abs() <= 0.1 * stripe.distance
                });
                assert!(on_a_line, "{what}: a stripe at {} m where the labels show none: {runs:?}", stripe.distance);
            }
            // A robot's grey parts: some obstacle no farther than where the labels show them.
            if let Some(truth) = truth_contact(&runs, &[Truth::RedBody, Truth::BlueBody]) {
                let nearest = line.objects.objects.iter().map(|object| object.distance).fold(f64::INFINITY, f64::min);
                assert!(
                    nearest <= truth * (1.0 + RELATIVE_TOLERANCE),
                    "{what}: robot body at {truth}, nearest {nearest}"
                );
            }
        }
    }
    println!("lines crossing ball, red robot, blue robot, goal: {crossings:?}");
    assert!(crossings.iter().all(|&count| count >= 2), "{crossings:?}");
}
