//! Drawing the field from above in a plotters chart, field frame, metres: the carpet with its cut
//! corners, the goals, the six markers in their band colours, and the Gaussians of beliefs as
//! ellipses.

use anyhow::Result;
use cmpack_field::{Field, FieldColor, GoalEnd};
use cmpack_geometry::Gaussian2;
use cmpack_geometry::frames::Field as FieldFrame;
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::figure::drawing;

/// A chart of field-frame metres on a plotters backend (a bitmap unless said otherwise).
pub type FieldChart<'a, 'b, DB = BitMapBackend<'b>> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The colour a field colour class is drawn in.
pub fn class_colour(class: FieldColor) -> RGBColor {
    match class {
        FieldColor::Yellow => RGBColor(230, 200, 0),
        FieldColor::Cyan => RGBColor(0, 170, 230),
        FieldColor::Pink => RGBColor(240, 90, 170),
        FieldColor::Green => RGBColor(40, 150, 60),
        _ => RGBColor(120, 120, 120),
    }
}

/// The part of the field a chart shows, field frame, metres.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldView {
    /// The x shown.
    pub x: std::ops::Range<f64>,
    /// The y shown.
    pub y: std::ops::Range<f64>,
}

impl FieldView {
    /// The pieces of the polyline `points` inside the view (plotters does not clip paths): a piece
    /// ends where a point leaves the view, so lines should be sampled finely.
    pub fn clip(&self, points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
        let mut pieces: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for &(x, y) in points {
            if self.x.contains(&x) && self.y.contains(&y) {
                if let Some(piece) = pieces.last_mut() {
                    piece.push((x, y));
                }
            } else if pieces.last().is_some_and(|piece| !piece.is_empty()) {
                pieces.push(Vec::new());
            }
        }
        pieces.retain(|piece| piece.len() > 1);
        pieces
    }
}

/// A chart titled `caption` over `view` (metres), axes labelled, on `area`.
pub fn field_chart<'a, 'b, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    view: &FieldView,
) -> Result<FieldChart<'a, 'b, DB>> {
    let mut chart = drawing(
        ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 17))
            .margin(8)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(view.x.clone(), view.y.clone()),
        "the chart",
    )?;
    drawing(
        chart
            .configure_mesh()
            .x_desc("field x (m)")
            .y_desc("field y (m)")
            .light_line_style(RGBColor(235, 235, 235))
            .label_style(("sans-serif", 12))
            .draw(),
        "the axes",
    )?;
    Ok(chart)
}

/// The carpet's outline with its cut corners, the goals in their colours and the markers.
pub fn draw_field(chart: &mut FieldChart, field: &Field) -> Result<()> {
    drawing(chart.draw_series([Polygon::new(carpet_outline(field), RGBColor(225, 240, 225).filled())]), "the carpet")?;
    draw_field_markings(chart, field)
}

/// The carpet's outline, closed: the walls with the corners cut, field frame, metres.
pub fn carpet_outline(field: &Field) -> Vec<(f64, f64)> {
    let (x, y, cut) = (field.half_length(), field.half_width(), field.carpet.corner_cut);
    vec![
        (x - cut, y),
        (-x + cut, y),
        (-x, y - cut),
        (-x, -y + cut),
        (-x + cut, -y),
        (x - cut, -y),
        (x, -y + cut),
        (x, y - cut),
        (x - cut, y),
    ]
}

/// What is drawn over the carpet: the walls, the halfway line, the goals in their colours and the markers.
pub fn draw_field_markings<DB: DrawingBackend>(chart: &mut FieldChart<'_, '_, DB>, field: &Field) -> Result<()> {
    let (x, y) = (field.half_length(), field.half_width());
    drawing(chart.draw_series([PathElement::new(carpet_outline(field), BLACK.stroke_width(2))]), "the walls")?;
    let halfway = vec![(0.0, -y), (0.0, y)];
    drawing(chart.draw_series([PathElement::new(halfway, RGBColor(160, 160, 160))]), "the halfway line")?;
    for end in GoalEnd::BOTH {
        let (inner, outer) = (end.x_sign() * x, end.x_sign() * (x + field.goals.depth));
        let half = field.goals.width / 2.0;
        let colour = class_colour(field.goal_colour(end));
        drawing(chart.draw_series([Rectangle::new([(inner, -half), (outer, half)], colour.filled())]), "a goal")?;
    }
    let radius = field.marker_shape.radius;
    for marker in &field.markers {
        let (mx, my) = (marker.x, marker.y);
        let top = Rectangle::new([(mx - radius, my), (mx + radius, my + radius)], class_colour(marker.top).filled());
        let bottom =
            Rectangle::new([(mx - radius, my - radius), (mx + radius, my)], class_colour(marker.bottom).filled());
        drawing(chart.draw_series([top, bottom]), "a marker")?;
    }
    Ok(())
}

/// Draws `paths`, clipped to `view`, in `style`, with a legend entry `label` if given.
pub fn draw_paths<'a, 'b: 'a>(
    chart: &mut FieldChart<'a, 'b>,
    view: &FieldView,
    paths: &[Vec<(f64, f64)>],
    style: ShapeStyle,
    label: Option<&str>,
) -> Result<()> {
    let pieces: Vec<Vec<(f64, f64)>> = paths.iter().flat_map(|path| view.clip(path)).collect();
    let series = drawing(chart.draw_series(pieces.into_iter().map(|piece| PathElement::new(piece, style))), "a line")?;
    if let Some(label) = label {
        series.label(label).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
    }
    Ok(())
}

/// Draws the legend of the series labelled so far, in the lower left corner.
pub fn draw_legend<'a, 'b: 'a>(chart: &mut FieldChart<'a, 'b>) -> Result<()> {
    drawing(
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerLeft)
            .background_style(WHITE)
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .draw(),
        "the legend",
    )
}

/// The points of the `sigmas`-deviation ellipse of `gaussian`, closed.
pub fn ellipse(gaussian: &Gaussian2<FieldFrame>, sigmas: f64) -> Vec<(f64, f64)> {
    let axes = gaussian.ellipse_axes();
    let (sin, cos) = axes.major_angle.sin_cos();
    (0..=360)
        .map(|step| {
            let angle = f64::from(step) * std::f64::consts::TAU / 360.0;
            let (a, b) = (sigmas * axes.major_deviation * angle.cos(), sigmas * axes.minor_deviation * angle.sin());
            (gaussian.mean.x + cos * a - sin * b, gaussian.mean.y + sin * a + cos * b)
        })
        .collect()
}

/// A robot at `(x, y)` facing `heading`: a triangle pointing where it faces, `size` metres long.
pub fn robot_triangle(x: f64, y: f64, heading: f64, size: f64) -> Vec<(f64, f64)> {
    let point = |forward: f64, left: f64| {
        (x + forward * heading.cos() - left * heading.sin(), y + forward * heading.sin() + left * heading.cos())
    };
    vec![
        point(size * 0.6, 0.0),
        point(-size * 0.4, size * 0.35),
        point(-size * 0.4, -size * 0.35),
        point(size * 0.6, 0.0),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::Point2;

    #[test]
    fn a_round_gaussian_draws_a_circle_and_a_robot_points_where_it_faces() {
        let gaussian = Gaussian2::isotropic(Point2::new(1.0, -1.0), 0.5);
        for (x, y) in ellipse(&gaussian, 2.0) {
            assert!(((x - 1.0).hypot(y + 1.0) - 1.0).abs() < 1e-9);
        }
        let view = FieldView { x: 0.0..1.0, y: 0.0..1.0 };
        let pieces = view.clip(&[(0.1, 0.1), (0.2, 0.2), (2.0, 0.3), (0.4, 0.4), (0.5, 0.5), (0.6, 0.6)]);
        assert_eq!(pieces, [vec![(0.1, 0.1), (0.2, 0.2)], vec![(0.4, 0.4), (0.5, 0.5), (0.6, 0.6)]]);
        let triangle = robot_triangle(0.0, 0.0, std::f64::consts::FRAC_PI_2, 1.0);
        assert!(triangle[0].0.abs() < 1e-12 && (triangle[0].1 - 0.6).abs() < 1e-12);
    }
}
