//! Threshold learning on rendered frames (the CMPack'02 report, 1.3): a table learned from the
//! labels of 200 random views classifies 200 other random views (another seed, other poses) as
//! their labels say, on at least 98% of the pixels, with the camera's noise, vignetting and shading.

mod common;

use std::f64::consts::PI;

use cmpack_field::Field;
use cmpack_geometry::Pose2;
use cmpack_sim::render::{CameraEffects, Palette, RenderedView, RobotPlacement, Team, rendered_colour_classes};
use cmpack_vision::{DEFAULT_FALLOFF, TableBits, ThresholdLearner, ThresholdTable, UvOrder, YuvImage, classify};
use nalgebra::Point2;
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// A plausible game view: the viewer anywhere on the carpet facing anywhere, its head looking
/// around and somewhat down, usually a ball and a few robots.
fn random_view(rng: &mut Pcg64Mcg, seed: u64) -> RenderedView {
    let field = Field::default();
    let on_carpet = |rng: &mut Pcg64Mcg| loop {
        let (x, y) = (rng.random_range(-2.1..2.1), rng.random_range(-1.35..1.35));
        if field.contains(x, y) {
            return Point2::new(x, y);
        }
    };
    let viewer = on_carpet(rng);
    let pose = Pose2::new(viewer.x, viewer.y, rng.random_range(-PI..PI));
    let head = [rng.random_range(-0.6..0.15), rng.random_range(-1.2..1.2), 0.0];
    let ball = rng.random_bool(0.7).then(|| on_carpet(rng));
    let robots = (0..rng.random_range(0..4))
        .map(|index| RobotPlacement {
            team: if index % 2 == 0 { Team::Red } else { Team::Blue },
            robot_to_field: {
                let at = on_carpet(rng);
                Pose2::new(at.x, at.y, rng.random_range(-PI..PI))
            },
        })
        .collect();
    common::render(&common::scene(field.clone(), pose, head, ball, robots), CameraEffects::default(), seed)
}

fn image_of(view: &RenderedView) -> YuvImage {
    view.frame.to_yuv_image().unwrap()
}

#[test]
fn a_table_learned_from_200_views_classifies_200_others_as_labelled() {
    let classes = rendered_colour_classes(&Palette::default());
    let mut learner = ThresholdLearner::new(TableBits::default(), classes.len(), UvOrder::Uv).unwrap();
    let mut training_rng = Pcg64Mcg::seed_from_u64(2002);
    for seed in 0..200 {
        let view = random_view(&mut training_rng, seed);
        learner.add_image(&image_of(&view), &view.labels.classes).unwrap();
    }
    let table: ThresholdTable = learner.learn(DEFAULT_FALLOFF, &[]).unwrap();

    let mut test_rng = Pcg64Mcg::seed_from_u64(1998);
    let (mut right, mut total) = (0usize, 0usize);
    for seed in 1000..1200 {
        let view = random_view(&mut test_rng, seed);
        let mut classified = vec![0; view.labels.classes.len()];
        classify(&image_of(&view), &table, UvOrder::Uv, &mut classified);
        right += classified.iter().zip(&view.labels.classes).filter(|(a, b)| a == b).count();
        total += classified.len();
    }
    let accuracy = right as f64 / total as f64;
    println!("learned table: {:.3}% of the pixels of 200 unseen views as labelled", 100.0 * accuracy);
    assert!(accuracy >= 0.98, "accuracy {accuracy}");
}
