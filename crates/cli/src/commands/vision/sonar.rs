//! `cmpack sonar`: the visual sonar of one image: its scan lines drawn on it and, per line, the
//! objects found with their kind and ground distance.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use cmpack_aibo::CameraModel;
use cmpack_vision::sonar::{SonarLine, SonarObject, SonarParameters, VisualSonar};
use cmpack_vision::{ColorSegmenter, Segmentation, SegmenterOptions, YuvImage};
use serde::Serialize;

use super::camera_pose_args::CameraPoseArgs;
use super::field_classes::read_in_field_order;
use super::image_input::{ImageInputArgs, TableArgs};
use crate::output::{check_output_paths, check_png_paths, say, write_atomically};
use crate::sonar_picture::draw_sonar_lines;
use crate::values::whole_number;

/// Runs the visual sonar on an image taken with the given head pose (angles in radians, or degrees
/// with a `deg` suffix).
#[derive(Debug, Args)]
pub struct SonarArgs {
    /// The image (as `cmpack segment` reads them); its size must be the camera model's, 176x144.
    image: PathBuf,
    #[command(flatten)]
    table: TableArgs,
    #[command(flatten)]
    input: ImageInputArgs,
    #[command(flatten)]
    pose: CameraPoseArgs,
    /// A sonar parameter file (TOML; see config/vision/sonar.toml) instead of the built-in defaults.
    #[arg(long, value_name = "SONAR.toml")]
    sonar_parameters: Option<PathBuf>,
    /// Writes every visible line and the objects on it as JSON.
    #[arg(short = 'o', long = "output", value_name = "SONAR.json")]
    output: Option<PathBuf>,
    /// Draws the scan lines, their clear stretches and the objects found on the image, as PNG.
    #[arg(long, value_name = "OUT.png")]
    draw: Option<PathBuf>,
    /// How many times larger than the image the drawing is.
    #[arg(long, value_name = "N", default_value_t = 3, value_parser = whole_number::<u32>(1, 16))]
    draw_scale: u32,
}

/// The `--output` JSON document.
#[derive(Debug, Serialize)]
struct SonarDocument {
    body_height: f64,
    body_angle: f64,
    head_tilt: f64,
    head_pan: f64,
    head_roll: f64,
    lines: Vec<LineRecord>,
}

/// One line in the JSON document: angle in radians, ranges in metres, image points in pixels.
#[derive(Debug, Serialize)]
struct LineRecord {
    index: usize,
    angle: f64,
    image_start: [f64; 2],
    image_end: [f64; 2],
    visible_start: f64,
    visible_end: f64,
    clear_start: Option<f64>,
    clear_end: Option<f64>,
    objects: Vec<SonarObject>,
}

impl LineRecord {
    fn new(line: &SonarLine) -> Self {
        let (scan, objects) = (&line.line, &line.objects);
        Self {
            index: scan.index,
            angle: scan.angle_in_robot,
            image_start: [scan.image_start.x, scan.image_start.y],
            image_end: [scan.image_end.x, scan.image_end.y],
            visible_start: objects.visible_start,
            visible_end: objects.visible_end,
            clear_start: objects.clear_start,
            clear_end: objects.clear_end,
            objects: objects.objects.clone(),
        }
    }
}

impl SonarArgs {
    /// Runs the sonar and writes what was asked for; nothing is written if anything fails.
    pub fn run(self) -> Result<()> {
        check_png_paths(&[(self.draw.as_deref(), "--draw")])?;
        check_output_paths(&[(self.output.as_deref(), "--output"), (self.draw.as_deref(), "--draw")])?;
        let parameters = match &self.sonar_parameters {
            Some(path) => SonarParameters::from_toml_file(path)?,
            None => SonarParameters::default(),
        };
        let (table, classes) = read_in_field_order(&self.table.thresholds, &self.table.colors)?;
        let image = self.input.read_image(&self.image)?;
        let pose = self.pose.camera_pose(&image, &self.image)?;
        let (posture, head, camera) = (&pose.posture, &pose.head, &pose.camera);
        let options = SegmenterOptions { uv_order: self.input.uv_order.into(), merge_regions: false };
        let segmenter = ColorSegmenter::new(table, classes, options);
        let lines = &scan_lines(&image, camera, &segmenter, parameters)?;

        let mut outputs: Vec<(PathBuf, Vec<u8>)> = Vec::new();
        if let Some(path) = &self.output {
            let document = SonarDocument {
                body_height: posture.height(),
                body_angle: posture.angle(),
                head_tilt: head.tilt(),
                head_pan: head.pan(),
                head_roll: head.roll(),
                lines: lines.iter().map(LineRecord::new).collect(),
            };
            let mut json = serde_json::to_string_pretty(&document)?;
            json.push('\n');
            outputs.push((path.clone(), json.into_bytes()));
        }
        if let Some(path) = &self.draw {
            let picture = draw_sonar_lines(&image, lines, segmenter.classes(), self.draw_scale)?;
            outputs.push((path.clone(), picture));
        }
        for (path, bytes) in &outputs {
            write_atomically(path, bytes)?;
        }
        print_summary(lines)?;
        Ok(())
    }
}

/// Segments `image` with `segmenter` and runs the visual sonar over it as `camera` saw it: the
/// visible scan lines with the objects found on each.
pub fn scan_lines(
    image: &YuvImage,
    camera: &CameraModel,
    segmenter: &ColorSegmenter,
    parameters: SonarParameters,
) -> Result<Vec<SonarLine>> {
    let mut segmentation = Segmentation::new();
    segmenter.segment(image, &mut segmentation);
    let mut sonar = VisualSonar::new(parameters, segmenter.classes()).context("the visual sonar")?;
    Ok(sonar.observe(camera, &segmentation).to_vec())
}

fn print_summary(lines: &[SonarLine]) -> anyhow::Result<()> {
    say!("{} visible scan lines", lines.len());
    for line in lines {
        let objects = &line.objects;
        let mut text = format!(
            "{:>+5.0} deg: visible {:.2}-{:.2} m",
            line.line.angle_in_robot.to_degrees(),
            objects.visible_start,
            objects.visible_end
        );
        if let (Some(start), Some(end)) = (objects.clear_start, objects.clear_end) {
            text.push_str(&format!(", clear {start:.2}-{end:.2} m"));
        }
        for object in &objects.objects {
            text.push_str(&format!(", {} {:.2} m", object.kind.name(), object.distance));
        }
        say!("{text}");
    }
    Ok(())
}
