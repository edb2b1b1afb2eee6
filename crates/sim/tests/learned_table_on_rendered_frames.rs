//! Threshold learning on rendered frames (the CMPack'02 report, 1.3): a table learned from the
//! labels of 200 random views classifies 200 other random views (another seed, other poses) as
//! their labels say, on at least 98% of the pixels, with the camera's noise, vignetting and shading.

mod common;

use cmpack_field::Field;
use cmpack_sim::random_scene;
use cmpack_sim::render::{CameraEffects, Palette, RenderedView, rendered_colour_classes};
use cmpack_vision::{DEFAULT_FALLOFF, TableBits, ThresholdLearner, ThresholdTable, UvOrder, YuvImage, classify};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// A random game view (`random_scene`) rendered with the camera's noise, vignetting and shading.
fn random_view(rng: &mut Pcg64Mcg, seed: u64) -> RenderedView {
    common::render(&random_scene(&Field::default(), rng), CameraEffects::default(), seed)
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
