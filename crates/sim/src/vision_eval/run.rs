//! The evaluation's loop: random game views rendered with sensor noise, the whole vision run on
//! each through the true head pose, every frame scored, and the report of it all.

use cmpack_field::Field;
use cmpack_vision::objects::{ObjectDetector, ObjectParameters};
use cmpack_vision::{Segmentation, SegmenterOptions};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use serde::Serialize;

use crate::render::{RenderParameters, Renderer, ViewTruth, shipped_segmenter};
use crate::vision_eval::{TallySummary, VisionScores};
use crate::{SimError, random_scene};

/// What the evaluation found, per kind of object (`cmpack eval vision -o`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VisionReport {
    /// Views rendered.
    pub frames: u32,
    /// Seed of the scenes and the sensor noise.
    pub seed: u64,
    /// The ball.
    pub ball: TallySummary,
    /// The markers.
    pub markers: TallySummary,
    /// The goal edges (both sides, both goals).
    pub goal_edges: TallySummary,
    /// The goal centres.
    pub goal_centres: TallySummary,
    /// The robots.
    pub robots: TallySummary,
}

/// Renders `frames` random views of the default field from `seed`, sees each with the detectors of
/// `parameters` and scores what they report; `progress` hears the number of frames done after each.
pub fn run_vision_eval(
    frames: u32,
    seed: u64,
    parameters: ObjectParameters,
    mut progress: impl FnMut(u32),
) -> Result<VisionReport, SimError> {
    let field = Field::default();
    let detector = ObjectDetector::new(parameters, &field);
    let segmenter = shipped_segmenter(SegmenterOptions::default())?;
    let mut renderer = Renderer::new(RenderParameters::default());
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let mut segmentation = Segmentation::new();
    let mut scores = VisionScores::default();
    for frame in 0..frames {
        let scene = random_scene(&field, &mut rng);
        let view = renderer.render(&scene, &mut rng);
        let image = view.frame.to_yuv_image().map_err(SimError::Frame)?;
        segmenter.segment(&image, &mut segmentation);
        let percepts = detector.detect(&segmentation, &view.camera);
        scores.add_frame(&scene, &view, &ViewTruth::new(&view, &scene), &percepts);
        progress(frame + 1);
    }
    Ok(VisionReport {
        frames,
        seed,
        ball: scores.ball.summary(),
        markers: scores.markers.summary(),
        goal_edges: scores.goal_edges.summary(),
        goal_centres: scores.goal_centres.summary(),
        robots: scores.robots.summary(),
    })
}
