//! `cmpack see`: the whole vision of one frame (low level and every high-level detector) seen
//! through a given head pose, as JSON percepts and a picture of what was found.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use cmpack_aibo::{
    BodyPosture, CameraModel, DEFAULT_STANCE_BODY_ANGLE, DEFAULT_STANCE_BODY_HEIGHT, HeadAngles, HeadGeometry,
};
use cmpack_field::{ColourClass, Field};
use cmpack_sim::render::{RenderParameters, rendered_colour_classes, rendered_threshold_table};
use cmpack_vision::objects::{ObjectDetector, ObjectParameters};
use cmpack_vision::{
    ColorClasses, ColorSegmenter, Segmentation, SegmenterOptions, ThresholdTable, YuvImage, read_yuv_image,
};

use super::percepts_document::PerceptsDocument;
use super::see_drawing::{Drawing, draw_percepts};
use super::vision_input::{InputFormatArg, parse_size};
use crate::output::write_atomically;
use crate::picture::png_from_rgb;
use crate::values::{parse_angle, parse_metres, parse_tuple};

/// Finds the ball, markers, goals and robots in one frame (angles in radians, or degrees with a `deg` suffix).
#[derive(Debug, Args)]
pub struct SeeArgs {
    /// The frame.
    image: PathBuf,
    /// Image format [default: from the extension: .yuv planar, .yuyv packed, .jpg/.jpeg rgb, else yuv-png].
    #[arg(long, value_enum, value_name = "F")]
    input_format: Option<InputFormatArg>,
    /// Image size, required for raw formats, checked for PNG/JPEG.
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    size: Option<(usize, usize)>,
    /// Head angles TILT,PAN,ROLL when the frame was taken.
    #[arg(long, value_name = "TILT,PAN,ROLL", allow_hyphen_values = true, value_parser = parse_head)]
    head: [f64; 3],
    /// Body-centre height in metres; the default is the default stance's.
    #[arg(long, value_name = "H", allow_hyphen_values = true, value_parser = parse_metres, default_value_t = DEFAULT_STANCE_BODY_HEIGHT)]
    body_height: f64,
    /// Body pitch, positive nose down; the default is the default stance's.
    #[arg(long, value_name = "P", allow_hyphen_values = true, value_parser = parse_angle, default_value_t = DEFAULT_STANCE_BODY_ANGLE)]
    body_angle: f64,
    /// CMVision threshold map (.tm) [default: the table for rendered frames]; needs --colors.
    #[arg(long, value_name = "T.tm", requires = "colors")]
    thresholds: Option<PathBuf>,
    /// CMVision colour classes (.col), in the field's class order; needs --thresholds.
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

fn parse_head(text: &str) -> Result<[f64; 3], String> {
    parse_tuple(text, "TILT,PAN,ROLL", [parse_angle, parse_angle, parse_angle])
}

/// The segmenter for frames rendered with the default renderer parameters.
pub fn rendered_frame_segmenter() -> ColorSegmenter {
    let parameters = RenderParameters::default();
    let table = rendered_threshold_table(&parameters.palette, &parameters.effects);
    ColorSegmenter::new(table, rendered_colour_classes(&parameters.palette), SegmenterOptions::default())
}

/// Refuses colour classes whose order differs from the field's, which the detectors rely on.
fn check_class_order(classes: &ColorClasses, path: &Path) -> Result<()> {
    for class in &ColourClass::ALL[1..] {
        match classes.index_of(class.name()) {
            Some(index) if index == class.index() => {}
            Some(index) => bail!(
                "{}: class \"{}\" has index {index}; the detectors need it at {}",
                path.display(),
                class.name(),
                class.index()
            ),
            None => bail!(
                "{}: no class named \"{}\" (the detectors need it at {})",
                path.display(),
                class.name(),
                class.index()
            ),
        }
    }
    Ok(())
}

impl SeeArgs {
    fn segmenter(&self) -> Result<ColorSegmenter> {
        match (&self.thresholds, &self.colors) {
            (Some(thresholds), Some(colors)) => {
                let classes = ColorClasses::read_col(colors)?;
                check_class_order(&classes, colors)?;
                Ok(ColorSegmenter::new(ThresholdTable::read_tm(thresholds)?, classes, SegmenterOptions::default()))
            }
            _ => Ok(rendered_frame_segmenter()),
        }
    }

    fn read_image(&self) -> Result<YuvImage> {
        let format = self.input_format.unwrap_or_else(|| InputFormatArg::guess(&self.image));
        Ok(read_yuv_image(&self.image, format.format(), self.size)?)
    }

    /// Sees the frame, writes what was asked for and prints a summary.
    pub fn run(self) -> Result<()> {
        let field = match &self.field {
            Some(path) => Field::from_toml_file(path)?,
            None => Field::default(),
        };
        let parameters = match &self.parameters {
            Some(path) => ObjectParameters::from_toml_file(path)?,
            None => ObjectParameters::default(),
        };
        let head_geometry = HeadGeometry::default();
        let posture = BodyPosture::new(self.body_height, self.body_angle)?;
        let [tilt, pan, roll] = self.head;
        let head = HeadAngles::new(tilt, pan, roll, &head_geometry).context("--head")?;
        let segmenter = self.segmenter()?;
        let image = self.read_image()?;
        let camera = CameraModel::new(&head_geometry, &posture, &head);
        if (camera.intrinsics.width as usize, camera.intrinsics.height as usize) != (image.width(), image.height()) {
            bail!(
                "{}: the frame is {}x{}, the camera's is {}x{}",
                self.image.display(),
                image.width(),
                image.height(),
                camera.intrinsics.width,
                camera.intrinsics.height
            );
        }
        let mut segmentation = Segmentation::new();
        segmenter.segment(&image, &mut segmentation);
        let percepts = ObjectDetector::new(parameters, &field).detect(&segmentation, &camera);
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
        print_summary(&document);
        Ok(())
    }
}

fn print_summary(document: &PerceptsDocument) {
    let describe = |what: &str, record: &super::percepts_document::ObjectRecord| {
        println!(
            "{what:<24} {:>6.2} m at {:>7.1} deg, confidence {:.2}",
            record.distance,
            record.bearing.to_degrees(),
            record.confidence
        );
    };
    match &document.ball {
        Some(ball) => describe("ball", ball),
        None => println!("ball                     not seen"),
    }
    for marker in &document.markers {
        describe(&format!("marker {}", marker.id), &marker.object);
    }
    for goal in &document.goals {
        let name = goal.color.name();
        for (part, record) in
            [("centre", &goal.center), ("left edge", &goal.left_edge), ("right edge", &goal.right_edge)]
        {
            if let Some(record) = record {
                describe(&format!("{name} goal {part}"), record);
            }
        }
    }
    for robot in &document.robots {
        describe(&format!("{} robot", robot.team.name()), &robot.object);
    }
}
