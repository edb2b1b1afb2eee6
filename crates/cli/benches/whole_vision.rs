//! The whole vision of one 176x144 rendered frame on one core: the low level (table lookup to merged,
//! sorted regions) and every high-level detector (ball, markers, goals, robots). Budget: 100 us per frame.
//! Three views: down the field with the ball, a goal, markers and four robots; towards a corner
//! with a goal edge and two markers; the ball close at the image edge.

use std::hint::black_box;

use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::frames::{self, Robot};
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::render::{RenderParameters, Renderer, RobotPlacement, Scene, Team, Viewer};
use cmpack_vision::objects::{ObjectDetector, ObjectParameters};
use cmpack_vision::{ColorClasses, ColorSegmenter, Segmentation, SegmenterOptions, ThresholdTable, YuvImage};
use criterion::{Criterion, criterion_group, criterion_main};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// A scene seen from `pose` with head `tilt`, `pan`, the ball at `ball` and robots `(team, x, y, theta)`.
fn scene(
    pose: Isometry2<Robot, frames::Field>,
    tilt: f64,
    pan: f64,
    ball: Option<Point2<frames::Field>>,
    robots: &[(Team, f64, f64, f64)],
) -> Scene {
    let geometry = HeadGeometry::default();
    let head = HeadAngles::new(tilt, pan, 0.0, &geometry).unwrap();
    let viewer = Viewer { robot_to_field: pose, posture: BodyPosture::default(), head };
    let robots = robots
        .iter()
        .map(|&(team, x, y, theta)| RobotPlacement { team, robot_to_field: Isometry2::new(x, y, theta) })
        .collect();
    Scene::new(Field::default(), geometry, viewer, ball, robots).unwrap()
}

fn frames() -> Vec<(&'static str, YuvImage, cmpack_aibo::CameraModel)> {
    let busy = [
        (Team::Red, 0.6, 0.3, 2.8),
        (Team::Red, 1.4, -0.5, 2.0),
        (Team::Blue, 1.0, 0.0, 0.3),
        (Team::Blue, 1.9, 0.1, 3.1),
    ];
    let scenes = [
        ("busy", scene(Isometry2::new(-0.5, 0.2, 0.0), -0.1, 0.1, Some(Point2::new(0.3, 0.1)), &busy)),
        ("corner", scene(Isometry2::new(0.3, 0.2, 0.5), 0.08, 0.3, None, &[(Team::Blue, 1.5, 0.9, 1.0)])),
        ("ball_at_edge", scene(Isometry2::new(0.0, 0.0, 0.0), -0.6, 0.0, Some(Point2::new(0.25, 0.1)), &[])),
    ];
    let mut renderer = Renderer::new(RenderParameters::default());
    let mut rng = Pcg64Mcg::seed_from_u64(1);
    scenes
        .into_iter()
        .map(|(name, scene)| {
            let view = renderer.render(&scene, &mut rng);
            (name, view.frame.to_yuv_image().unwrap(), view.camera)
        })
        .collect()
}

fn whole_vision(criterion: &mut Criterion) {
    // The table shipped for rendered frames.
    let shipped = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/vision");
    let table = ThresholdTable::read_tm(&shipped.join("rendered.tm")).unwrap();
    let classes = ColorClasses::read_col(&shipped.join("rendered.col")).unwrap();
    let segmenter = ColorSegmenter::new(table, classes, SegmenterOptions::default());
    let detector = ObjectDetector::new(ObjectParameters::default(), &Field::default());
    let mut segmentation = Segmentation::new();
    let mut group = criterion.benchmark_group("whole_vision");
    for (name, frame, camera) in frames() {
        group.bench_function(name, |bencher| {
            bencher.iter(|| {
                segmenter.segment(black_box(&frame), &mut segmentation);
                black_box(detector.detect(&segmentation, &camera))
            })
        });
        group.bench_function(format!("{name}/high_level_only"), |bencher| {
            segmenter.segment(&frame, &mut segmentation);
            bencher.iter(|| black_box(detector.detect(black_box(&segmentation), &camera)))
        });
    }
    group.finish();
}

criterion_group!(benches, whole_vision);
criterion_main!(benches);
