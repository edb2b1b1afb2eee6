//! `cmpack see`: the whole vision of one frame (low level and every high-level detector) seen
//! through a given head pose, as JSON percepts and a picture of what was found.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use cmpack_field::Field;
use cmpack_sim::render::shipped_segmenter;
use cmpack_vision::objects::{ObjectDetector, ObjectParameters};
use cmpack_vision::{ColorSegmenter, Segmentation, SegmenterOptions};

use super::camera_pose_args::CameraPoseArgs;
use super::field_classes::read_in_field_order;
use super::image_input::ImageInputArgs;
use super::percepts_document::PerceptsDocument;
use super::see_drawing::{Drawing, draw_percepts};
use crate::output::{check_output_paths, check_png_paths, say, write_atomically};
use crate::picture::png_from_rgb;

/// Finds the ball, markers, goals and robots in one frame (angles in radians, or degrees with a `deg` suffix).
#[derive(Debug, Args)]
pub struct SeeArgs {
    /// The frame.
    image: PathBuf,
    #[command(flatten)]
    input: ImageInputArgs,
    #[command(flatten)]
    pose: CameraPoseArgs,
    /// CMVision threshold map (.tm) [default: the table for rendered frames]; needs --colors.
    #[arg(long, value_name = "T.tm", requires = "colors")]
    thresholds: Option<PathBuf>,
    /// CMVision colour classes (.col), found by name in any order (orange or ball, pink, yellow,
    /// cyan or sky-blue, green, white, red, blue; orange is needed); needs --thresholds.
    #[arg(long, value_name = "C.col", requires = "thresholds")]
    colors: Option<PathBuf>,
    /// The detectors' parameter file (TOML) instead of the built-in defaults.
    #[arg(long, value_name = "OBJECTS.toml")]
    parameters: Option<PathBuf>,
    /// A field file (TOML) instead of the built-in field.
    #[arg(long, value_name = "FIELD.toml")]
    field: Option<PathBuf>,
    /// Writes the frame, enlarged, with what was found drawn over it, as PNG.
    #[arg(long, value_name = "OUT.png")]
    draw: Option<PathBuf>,
    /// Writes the percepts as JSON.
    #[arg(short = 'o', long = "output", value_name = "PERCEPTS.json")]
    output: Option<PathBuf>,
}

impl SeeArgs {
    fn segmenter(&self) -> Result<ColorSegmenter> {
        match (&self.thresholds, &self.colors) {
            (Some(thresholds), Some(colors)) => {
                let (table, classes) = read_in_field_order(thresholds, colors)?;
                let options = SegmenterOptions { uv_order: self.input.uv_order.into(), ..SegmenterOptions::default() };
                Ok(ColorSegmenter::new(table, classes, options))
            }
            _ => shipped_segmenter(SegmenterOptions::default()).context("the built-in table for rendered frames"),
        }
    }

    /// Sees the frame, writes what was asked for and prints a summary.
    pub fn run(self) -> Result<()> {
        check_png_paths(&[(self.draw.as_deref(), "--draw")])?;
        check_output_paths(&[(self.output.as_deref(), "--output"), (self.draw.as_deref(), "--draw")])?;
        let field = match &self.field {
            Some(path) => Field::from_toml_file(path)?,
            None => Field::default(),
        };
        let parameters = match &self.parameters {
            Some(path) => ObjectParameters::from_toml_file(path)?,
            None => ObjectParameters::default(),
        };
        let segmenter = self.segmenter()?;
        let image = self.input.read_image(&self.image)?;
        let pose = self.pose.camera_pose(&image, &self.image)?;
        let mut segmentation = Segmentation::new();
        segmenter.segment(&image, &mut segmentation);
        let percepts = ObjectDetector::new(parameters, &field).detect(&segmentation, &pose.camera);
        let document = PerceptsDocument::new(&percepts, &field);
        let mut outputs: Vec<(PathBuf, Vec<u8>)> = Vec::new();
        if let Some(path) = &self.output {
            let mut json = serde_json::to_vec_pretty(&document)?;
            json.push(b'\n');
            outputs.push((path.clone(), json));
        }
        if let Some(path) = &self.draw {
            let mut drawing = Drawing::enlarged(image.width(), image.height(), &image.to_rgb());
            draw_percepts(&mut drawing, &segmentation, &percepts);
            outputs.push((path.clone(), png_from_rgb(drawing.width, drawing.height, &drawing.rgb)?));
        }
        for (path, bytes) in &outputs {
            write_atomically(path, bytes)?;
        }
        print_summary(&document)?;
        Ok(())
    }
}

fn print_summary(document: &PerceptsDocument) -> anyhow::Result<()> {
    let describe = |what: &str, record: &super::percepts_document::ObjectRecord| -> anyhow::Result<()> {
        say!(
            "{what:<24} {:>6.2} m at {:>7.1} deg, confidence {:.2}",
            record.distance,
            record.bearing.to_degrees(),
            record.confidence
        );
        Ok(())
    };
    match &document.ball {
        Some(ball) => describe("ball", ball)?,
        None => say!("ball                     not seen"),
    }
    for marker in &document.markers {
        describe(&format!("marker {}", marker.id), &marker.object)?;
    }
    for goal in &document.goals {
        let name = goal.color.name();
        for (part, record) in
            [("centre", &goal.center), ("left edge", &goal.left_edge), ("right edge", &goal.right_edge)]
        {
            if let Some(record) = record {
                describe(&format!("{name} goal {part}"), record)?;
            }
        }
    }
    for robot in &document.robots {
        describe(&format!("{} robot", robot.team.name()), &robot.object)?;
    }
    Ok(())
}
