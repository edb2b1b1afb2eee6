//! `cmpack eval vision`: renders random, plausible game views with sensor noise, runs the whole
//! vision on each through the true head pose, and scores what it reports against the truth.
//!
//! What counts, per kind: the ball must be found when at least 30 of its pixels are visible (errors
//! within 1.5 m), and a ball reported in a frame where none is visible is false; a marker must be
//! found when both its bands are fully in view (off the image border, not occluded), its identity is
//! checked on those, and a reported marker with no visible marker near its bearing is false; a goal
//! edge must be found when both its corners are in the image and not hidden, and an edge reported
//! far from its post's bearing is false; a goal centre must be found when 200 of the goal's pixels
//! are visible; a robot when 30 of its uniform pixels are, and a robot reported outside the bearings
//! its team's visible uniforms span (give or take 5 degrees) is false.

use std::path::PathBuf;

use anyhow::{Context, Result, ensure};
use clap::Args;
use cmpack_field::Field;
use cmpack_sim::random_scene;
use cmpack_sim::render::{RenderParameters, Renderer, ViewTruth, shipped_segmenter};
use cmpack_vision::objects::{ObjectDetector, ObjectParameters};
use cmpack_vision::{Segmentation, SegmenterOptions};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use serde::Serialize;

use super::eval_scoring::VisionScores;
use super::eval_tally::TallySummary;
use crate::output::write_atomically;

/// Scores the high-level vision over random rendered views.
#[derive(Debug, Args)]
pub struct EvalVisionArgs {
    /// How many views to render.
    #[arg(long, default_value_t = 2000)]
    frames: u32,
    /// Seed of the scenes and the sensor noise.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The detectors' parameter file (TOML) instead of the built-in defaults.
    #[arg(long, value_name = "OBJECTS.toml")]
    parameters: Option<PathBuf>,
    /// Writes the results as JSON.
    #[arg(short = 'o', long = "output", value_name = "REPORT.json")]
    output: Option<PathBuf>,
}

/// The `--output` document.
#[derive(Debug, Serialize)]
struct VisionReport {
    frames: u32,
    seed: u64,
    ball: TallySummary,
    markers: TallySummary,
    goal_edges: TallySummary,
    goal_centres: TallySummary,
    robots: TallySummary,
}

impl EvalVisionArgs {
    /// Renders, sees and scores every view, then prints the table and writes the JSON.
    pub fn run(self) -> Result<()> {
        ensure!(self.frames > 0, "--frames must be at least 1");
        let parameters = match &self.parameters {
            Some(path) => ObjectParameters::from_toml_file(path)?,
            None => ObjectParameters::default(),
        };
        let field = Field::default();
        let detector = ObjectDetector::new(parameters, &field);
        let segmenter =
            shipped_segmenter(SegmenterOptions::default()).context("the built-in table for rendered frames")?;
        let mut renderer = Renderer::new(RenderParameters::default());
        let mut rng = Pcg64Mcg::seed_from_u64(self.seed);
        let mut segmentation = Segmentation::new();
        let mut scores = VisionScores::default();
        let report_every = (self.frames / 10).max(1);
        for frame in 0..self.frames {
            let scene = random_scene(&field, &mut rng);
            let view = renderer.render(&scene, &mut rng);
            let image = view.frame.to_yuv_image().map_err(anyhow::Error::msg)?;
            segmenter.segment(&image, &mut segmentation);
            let percepts = detector.detect(&segmentation, &view.camera);
            scores.add_frame(&scene, &view, &ViewTruth::new(&view, &scene), &percepts);
            if (frame + 1) % report_every == 0 {
                eprintln!("{} / {} frames", frame + 1, self.frames);
            }
        }
        let report = VisionReport {
            frames: self.frames,
            seed: self.seed,
            ball: scores.ball.summary(),
            markers: scores.markers.summary(),
            goal_edges: scores.goal_edges.summary(),
            goal_centres: scores.goal_centres.summary(),
            robots: scores.robots.summary(),
        };
        print_table(&report);
        if let Some(path) = &self.output {
            let mut json = serde_json::to_vec_pretty(&report)?;
            json.push(b'\n');
            write_atomically(path, &json)?;
        }
        Ok(())
    }
}

fn print_table(report: &VisionReport) {
    let percent = |value: Option<f64>| value.map_or("-".to_owned(), |v| format!("{:.1}%", 100.0 * v));
    let degrees = |value: Option<f64>| value.map_or("-".to_owned(), |v| format!("{v:.2}"));
    println!("{} frames, seed {}", report.frames, report.seed);
    println!(
        "{:<12} {:>9} {:>9} {:>9} {:>11} {:>10} {:>9} {:>10} {:>9} {:>9}",
        "object", "eligible", "found", "rate", "false", "false rate", "dist med", "dist p90", "bear med", "bear p90"
    );
    let rows = [
        ("ball", &report.ball),
        ("markers", &report.markers),
        ("goal edges", &report.goal_edges),
        ("goal centres", &report.goal_centres),
        ("robots", &report.robots),
    ];
    for (name, tally) in rows {
        println!(
            "{:<12} {:>9} {:>9} {:>9} {:>5} / {:<5} {:>10} {:>9} {:>10} {:>9} {:>9}",
            name,
            tally.eligible,
            tally.detected,
            percent(tally.detection_rate),
            tally.false_positives,
            tally.negatives,
            percent(tally.false_positive_rate),
            percent(tally.distance_error_median),
            percent(tally.distance_error_p90),
            degrees(tally.bearing_error_median_deg),
            degrees(tally.bearing_error_p90_deg),
        );
    }
    println!("marker identity accuracy: {}", percent(report.markers.identity_accuracy));
    println!("(bearing errors in degrees; ball errors within 1.5 m; false rate of the ball over frames without one)");
}
