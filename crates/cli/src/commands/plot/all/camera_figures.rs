//! The gallery's two figures of camera frames, both rendered by the simulator and classified with
//! the threshold table shipped for rendered frames (built into the library, so nothing is read from
//! disk): the colour segmentation (the report's Figure 1) and the visual sonar's scan lines (Figure 6).

use anyhow::{Result, anyhow};
use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::render::{RenderParameters, RenderedView, RobotPlacement, Team, shipped_segmenter};
use cmpack_vision::sonar::SonarParameters;
use cmpack_vision::{ColorSegmenter, Segmentation, SegmenterOptions, YuvImage};
use plotters::style::RGBColor;

use crate::commands::simulator::render::ViewRequest;
use crate::commands::vision::segment::source_and_classified;
use crate::commands::vision::sonar::scan_lines;
use crate::raster_figure::{KeyEntry, KeyMark, PanelAxes, Raster, RasterFigure, RasterPanel};
use crate::sonar_picture::{sonar_key, sonar_lines_raster};

/// How many times larger than the frame the segmentation's pictures are shown.
const SEGMENTATION_SCALE: usize = 3;
/// How many times larger than the frame the sonar's drawing is made.
const SONAR_DRAWING_SCALE: u32 = 4;

/// The goalie's view from in front of its own goal down the field (`docs/render/`'s `from-goal`):
/// the ball, two robots of each team and the far goal.
pub fn segmentation_view() -> ViewRequest {
    let robot = |team, x, y, theta| RobotPlacement { team, robot_to_field: Isometry2::new(x, y, theta) };
    ViewRequest {
        robot_to_field: Isometry2::new(-1.95, 0.1, 0.0),
        head: None,
        body_height: cmpack_aibo::DEFAULT_STANCE_BODY_HEIGHT,
        body_angle: cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE,
        ball_in_field: Some(Point2::new(0.4, -0.2)),
        robots: vec![
            robot(Team::Red, -0.6, 0.5, (-20.0f64).to_radians()),
            robot(Team::Red, 0.9, -0.3, 160.0f64.to_radians()),
            robot(Team::Blue, 0.2, 0.2, 10.0f64.to_radians()),
            robot(Team::Blue, 1.6, 0.6, 200.0f64.to_radians()),
        ],
        seed: 1,
    }
}

/// A view down the field from the centre spot with the head tilted down (`docs/sonar/`'s
/// `scan-lines`): the ball close ahead, a red and a blue robot, the yellow goal.
pub fn sonar_view() -> ViewRequest {
    ViewRequest {
        robot_to_field: Isometry2::new(0.0, 0.0, 0.0),
        head: Some([-0.3, 0.0, 0.0]),
        body_height: cmpack_aibo::DEFAULT_STANCE_BODY_HEIGHT,
        body_angle: cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE,
        ball_in_field: Some(Point2::new(0.5, 0.12)),
        robots: vec![
            RobotPlacement { team: Team::Red, robot_to_field: Isometry2::new(0.95, -0.3, 90.0f64.to_radians()) },
            RobotPlacement { team: Team::Blue, robot_to_field: Isometry2::new(1.4, 0.45, 3.0) },
        ],
        seed: 5,
    }
}

/// `request` rendered on the default field, and its frame as the vision reads it.
fn rendered(request: &ViewRequest) -> Result<(RenderedView, YuvImage)> {
    let (view, _) = request.render(Field::default(), RenderParameters::default())?;
    let image = view.frame.to_yuv_image().map_err(|error| anyhow!("the rendered frame: {error}"))?;
    Ok((view, image))
}

/// The segmenter with the shipped table for rendered frames.
fn segmenter(merge_regions: bool) -> Result<ColorSegmenter> {
    Ok(shipped_segmenter(SegmenterOptions { merge_regions, ..SegmenterOptions::default() })?)
}

/// Figure 1: the rendered frame and its colour classes side by side, with a key of the classes.
pub fn segmentation_png() -> Result<Vec<u8>> {
    let (_, image) = rendered(&segmentation_view())?;
    let segmenter = segmenter(true)?;
    let mut segmentation = Segmentation::new();
    segmenter.segment(&image, &mut segmentation);
    let [source, classified] = source_and_classified(&image, &segmenter, &segmentation);
    let (width, height) = (image.width(), image.height());
    let panel = |caption: &str, rgb| RasterPanel {
        caption: caption.to_owned(),
        raster: Raster { width, height, rgb }.scaled(SEGMENTATION_SCALE),
        axes: PanelAxes::image_pixels(width, height),
    };
    let key = segmenter
        .classes()
        .iter()
        .map(|class| {
            let [r, g, b] = class.display_rgb;
            KeyEntry::new(KeyMark::Swatch, RGBColor(r, g, b), class.name.clone())
        })
        .collect();
    let figure = RasterFigure {
        title: "Colour segmentation (CMPack'02 report, Figure 1), from the live code".to_owned(),
        panels: vec![
            panel("source: a frame rendered by the simulator", source),
            panel("classified with the shipped threshold table", classified),
        ],
        key,
        key_columns: 5,
    };
    figure.png()
}

/// Figure 6: the visual sonar's scan lines, clear stretches and objects drawn on a rendered frame.
pub fn sonar_png() -> Result<Vec<u8>> {
    let (view, image) = rendered(&sonar_view())?;
    let segmenter = segmenter(false)?;
    let parameters = SonarParameters::default();
    let spacing = parameters.line_spacing.to_degrees();
    let lines = scan_lines(&image, &view.camera, &segmenter, parameters)?;
    let raster = sonar_lines_raster(&image, &lines, segmenter.classes(), SONAR_DRAWING_SCALE)?;
    let figure = RasterFigure {
        title: "Radial scan lines of the visual sonar (CMPack'02 report, Figure 6), from the live code".to_owned(),
        panels: vec![RasterPanel {
            caption: format!(
                "a rendered frame; a scan line every {spacing:.0} deg on the ground, {} visible",
                lines.len()
            ),
            raster,
            axes: PanelAxes::image_pixels(image.width(), image.height()),
        }],
        key: sonar_key(segmenter.classes()),
        key_columns: 4,
    };
    figure.png()
}
