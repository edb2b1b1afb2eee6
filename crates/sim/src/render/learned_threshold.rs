//! The threshold table shipped for rendered frames, learned from rendered frames: random game views
//! rendered with the camera's effects teach `cmpack-vision`'s threshold learning through their
//! label images (the CMPack'02 report, 1.3), as a robot's table would be learned from labelled
//! camera frames.

use cmpack_field::Field;
use cmpack_vision::{DEFAULT_FALLOFF, LearningError, TableBits, ThresholdLearner, ThresholdTable, UvOrder};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

use super::{RenderParameters, Renderer, rendered_colour_classes};
use crate::random_scene;

/// How many random views the shipped table is learned from.
pub const LEARNING_VIEWS: usize = 200;
/// The seed of the shipped table's views.
pub const LEARNING_SEED: u64 = 2002;

/// A table learned from `views` random views on `field` (seeded by `seed`), rendered with
/// `parameters`, at CMVision's 4, 6, 6 bits with the default falloff and confidences.
pub fn learned_threshold_table(
    field: &Field,
    parameters: &RenderParameters,
    views: usize,
    seed: u64,
) -> Result<ThresholdTable, LearningError> {
    let classes = rendered_colour_classes(&parameters.palette);
    let mut learner = ThresholdLearner::new(TableBits::default(), classes.len(), UvOrder::Uv)?;
    let mut renderer = Renderer::new(*parameters);
    let mut scenes = Pcg64Mcg::seed_from_u64(seed);
    let mut noise = Pcg64Mcg::seed_from_u64(seed.wrapping_add(1));
    for _ in 0..views {
        let view = renderer.render(&random_scene(field, &mut scenes), &mut noise);
        let image = view.frame.to_yuv_image().map_err(LearningError::Parameter)?;
        learner.add_image(&image, &view.labels.classes)?;
    }
    learner.learn(DEFAULT_FALLOFF, &[])
}
