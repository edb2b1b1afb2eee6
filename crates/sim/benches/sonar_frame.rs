//! Speed of the visual sonar and the radial model per frame, on a rendered 176x144 view down the
//! field (ball, goal, four robots) segmented with the table shipped for rendered frames: tracing and
//! reading the visible scan lines, and one motion plus one vision update of the radial model. The
//! issue names no budget; a whole robot cycle has 40 ms at 25 Hz, and these should take a small part of it.

use std::hint::black_box;
use std::path::PathBuf;

use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::render::{RenderParameters, Renderer, RobotPlacement, Scene, Team, Viewer};
use cmpack_vision::sonar::{SonarParameters, VisualSonar};
use cmpack_vision::{ColorClasses, ColorSegmenter, Segmentation, SegmenterOptions, ThresholdTable};
use cmpack_world::{RadialModel, RadialParameters};
use criterion::{Criterion, criterion_group, criterion_main};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

fn busy_scene() -> Scene {
    let geometry = HeadGeometry::default();
    let posture = BodyPosture::default();
    let head = HeadAngles::new(-0.3, 0.1, 0.0, &geometry).unwrap();
    let viewer = Viewer { robot_to_field: Isometry2::new(-0.5, 0.2, 0.0), posture, head };
    let robots = [(Team::Red, 0.6, 0.3, 2.8), (Team::Red, 1.4, -0.5, 2.0), (Team::Blue, 1.0, 0.0, 0.3)]
        .map(|(team, x, y, theta)| RobotPlacement { team, robot_to_field: Isometry2::new(x, y, theta) })
        .to_vec();
    Scene::new(Field::default(), geometry, viewer, Some(Point2::new(0.3, 0.1)), robots).unwrap()
}

fn sonar_and_radial_model(criterion: &mut Criterion) {
    let scene = busy_scene();
    let view = Renderer::new(RenderParameters::default()).render(&scene, &mut Pcg64Mcg::seed_from_u64(0));
    let directory = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../config/vision");
    let table = ThresholdTable::read_tm(&directory.join("rendered.tm")).unwrap();
    let classes = ColorClasses::read_col(&directory.join("rendered.col")).unwrap();
    let segmenter = ColorSegmenter::new(table, classes, SegmenterOptions::default());
    let mut segmentation = Segmentation::new();
    segmenter.segment(&view.frame.to_yuv_image().unwrap(), &mut segmentation);
    let mut sonar = VisualSonar::new(SonarParameters::default(), segmenter.classes()).unwrap();
    criterion.bench_function("visual sonar of one rendered frame", |bencher| {
        bencher.iter(|| black_box(sonar.observe(&view.camera, &segmentation).len()));
    });
    let lines = sonar.observe(&view.camera, &segmentation).to_vec();
    let mut model = RadialModel::new(RadialParameters::default()).unwrap();
    let step = Isometry2::new(0.006, 0.0, 0.004);
    let mut now = 0.0;
    criterion.bench_function("radial model motion and vision update", |bencher| {
        bencher.iter(|| {
            now += 0.04;
            model.motion_update(&step).unwrap();
            model.vision_update(&lines, now);
        });
    });
}

criterion_group!(benches, sonar_and_radial_model);
criterion_main!(benches);
