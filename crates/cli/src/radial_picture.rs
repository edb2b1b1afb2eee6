//! The radial model drawn like the CMPack'02 report's Figure 7: seen from above with the robot's
//! forward direction up, the robot's body, 0.5 m and 1 m circles, the field the last frame saw in
//! light green, and every entry as a dot of its kind's colour, walls joined from bin to bin.

use anyhow::{Result, anyhow};
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Robot;
use cmpack_sim::render::RobotAppearance;
use cmpack_vision::sonar::{SonarLine, SonarObjectKind};
use cmpack_world::RadialModel;
use plotters::prelude::*;

use crate::picture::png_from_rgb;
use crate::raster_figure::{KeyEntry, KeyMark, Raster};

/// Colour of the field the last frame saw.
const SEEN_FIELD_COLOUR: RGBColor = RGBColor(205, 240, 205);
/// Colour of the distance circles.
const CIRCLE_COLOUR: RGBColor = RGBColor(160, 160, 160);
/// Radii of the distance circles, metres.
const CIRCLE_RADII: [f64; 2] = [0.5, 1.0];
/// Colour of the robot's body.
const ROBOT_COLOUR: RGBColor = RGBColor(60, 60, 60);
/// Radius of an entry's dot, pixels.
const ENTRY_DOT_RADIUS: i32 = 3;

/// The colour an entry of `kind` is drawn in.
fn kind_colour(kind: SonarObjectKind) -> RGBColor {
    match kind {
        SonarObjectKind::Wall => RGBColor(0, 0, 0),
        SonarObjectKind::Stripe => RGBColor(150, 150, 150),
        SonarObjectKind::Robot => RGBColor(110, 60, 160),
        SonarObjectKind::RedRobot => RGBColor(210, 20, 30),
        SonarObjectKind::BlueRobot => RGBColor(30, 50, 200),
        SonarObjectKind::Ball => RGBColor(255, 120, 0),
        SonarObjectKind::CyanGoal => RGBColor(0, 165, 225),
        SonarObjectKind::YellowGoal => RGBColor(220, 190, 0),
    }
}

/// How the picture maps the robot frame to pixels: `pixels_per_metre`, the robot's neck at the centre.
#[derive(Debug, Clone, Copy)]
struct TopView {
    centre: f64,
    pixels_per_metre: f64,
}

impl TopView {
    /// The pixel of a robot-frame point: forward is up, left is left.
    fn pixel(&self, point_in_robot: Point2<Robot>) -> (i32, i32) {
        let x = self.centre - point_in_robot.y * self.pixels_per_metre;
        let y = self.centre - point_in_robot.x * self.pixels_per_metre;
        (x.round() as i32, y.round() as i32)
    }
}

/// The model (and what `last_lines` saw) as a `size` x `size` PNG covering `extent` metres each side of the robot.
pub fn draw_radial_model(
    model: &RadialModel,
    last_lines: &[SonarLine],
    robot: &RobotAppearance,
    size: u32,
    extent: f64,
) -> Result<Vec<u8>> {
    let raster = radial_model_raster(model, last_lines, robot, size, extent)?;
    png_from_rgb(raster.width, raster.height, &raster.rgb)
}

/// The key of the picture: the field seen, the circles, the robot's body and each kind's colour.
pub fn radial_key() -> Vec<KeyEntry> {
    let mut key = vec![
        KeyEntry::new(KeyMark::Swatch, SEEN_FIELD_COLOUR, "field the last frame saw"),
        KeyEntry::new(KeyMark::Line, CIRCLE_COLOUR, "0.5 m and 1 m circles"),
        KeyEntry::new(KeyMark::Outline, ROBOT_COLOUR, "the robot's body, facing up"),
    ];
    for kind in SonarObjectKind::ALL {
        let mark = if kind == SonarObjectKind::Wall { KeyMark::Line } else { KeyMark::Dot };
        key.push(KeyEntry::new(mark, kind_colour(kind), kind.name().replace('_', " ")));
    }
    key
}

/// The model (and what `last_lines` saw) as a `size` x `size` picture covering `extent` metres each
/// side of the robot, forward up.
pub fn radial_model_raster(
    model: &RadialModel,
    last_lines: &[SonarLine],
    robot: &RobotAppearance,
    size: u32,
    extent: f64,
) -> Result<Raster> {
    let view = TopView { centre: f64::from(size) / 2.0, pixels_per_metre: f64::from(size) / (2.0 * extent) };
    let mut buffer = vec![255u8; (size * size * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (size, size)).into_drawing_area();
        let drawing_error = |error| anyhow!("drawing the radial model: {error:?}");
        let half_bin = model.parameters().bin_spacing / 2.0;
        for line in last_lines {
            let (near, far) = (line.objects.visible_start, line.objects.seen_until());
            let angle = line.line.angle_in_robot;
            let corners =
                [(near, angle - half_bin), (far, angle - half_bin), (far, angle + half_bin), (near, angle + half_bin)]
                    .map(|(range, angle)| view.pixel(Point2::new(range * angle.cos(), range * angle.sin())));
            root.draw(&Polygon::new(corners.to_vec(), SEEN_FIELD_COLOUR.filled())).map_err(drawing_error)?;
        }
        let neck = view.pixel(Point2::origin());
        for radius in CIRCLE_RADII {
            let pixels = (radius * view.pixels_per_metre).round() as i32;
            root.draw(&Circle::new(neck, pixels, CIRCLE_COLOUR.stroke_width(1))).map_err(drawing_error)?;
        }
        let [length, width, _] = robot.body_size;
        let body_centre_x = -robot.neck_ahead_of_body_centre;
        let front_left = view.pixel(Point2::new(body_centre_x + length / 2.0, width / 2.0));
        let back_right = view.pixel(Point2::new(body_centre_x - length / 2.0, -width / 2.0));
        root.draw(&Rectangle::new([front_left, back_right], ROBOT_COLOUR.stroke_width(2))).map_err(drawing_error)?;
        for kind in SonarObjectKind::ALL {
            let colour = kind_colour(kind);
            if kind == SonarObjectKind::Wall {
                for (first, second) in adjacent_pairs(model, kind) {
                    let ends = vec![view.pixel(first), view.pixel(second)];
                    root.draw(&PathElement::new(ends, colour.stroke_width(2))).map_err(drawing_error)?;
                }
            }
            for (_, entry) in model.entries_of(kind) {
                let dot = Circle::new(view.pixel(entry.point_in_robot), ENTRY_DOT_RADIUS, colour.filled());
                root.draw(&dot).map_err(drawing_error)?;
            }
        }
        root.present().map_err(drawing_error)?;
    }
    Ok(Raster { width: size as usize, height: size as usize, rgb: buffer })
}

/// The points of each two entries of `kind` in neighbouring bins that are close enough to be one thing
/// (no farther apart than the model's gap-filling distance).
pub fn adjacent_pairs(model: &RadialModel, kind: SonarObjectKind) -> Vec<(Point2<Robot>, Point2<Robot>)> {
    let bins = model.bin_count();
    (0..bins)
        .filter_map(|bin| {
            let first = model.entry(kind, bin)?.point_in_robot;
            let second = model.entry(kind, (bin + 1) % bins)?.point_in_robot;
            ((second - first).norm() <= model.parameters().max_fill_gap).then_some((first, second))
        })
        .collect()
}
