//! The goal's filters: the centre's rectangle ratio and green beneath it, and the five filters of a
//! goal edge (clear of the image border, upright, not goal colour or a uniform just outside, green
//! below its bottom corner, and the two distance estimates agreeing).

use cmpack_field::FieldColor;
use cmpack_geometry::frames::Image;
use cmpack_geometry::{Point2, Vector2};

use crate::low_level::segmenter::Segmentation;
use crate::objects::GoalParameters;
use crate::objects::confidence::gaussian_falloff;
use crate::objects::view_geometry::color_at;

/// The fraction of the in-image probe points that satisfy `accept`, `None` if no probe is in the image.
pub fn probe_fraction(
    segmentation: &Segmentation,
    probes: impl Iterator<Item = Point2<Image>>,
    accept: impl Fn(u8) -> bool,
) -> Option<f64> {
    let (mut inside, mut accepted) = (0u32, 0u32);
    for probe in probes {
        if let Some(color) = color_at(segmentation, probe.x.floor() as i64, probe.y.floor() as i64) {
            inside += 1;
            accepted += u32::from(accept(color));
        }
    }
    (inside > 0).then(|| f64::from(accepted) / f64::from(inside))
}

/// Points every pixel along the segment from `start` to `end`, moved by `offset`.
pub fn probes_along(
    start: Point2<Image>,
    end: Point2<Image>,
    offset: Vector2<Image>,
) -> impl Iterator<Item = Point2<Image>> {
    let count = (end - start).norm().ceil().max(1.0) as u32;
    (0..=count).map(move |step| start + (end - start) * (f64::from(step) / f64::from(count)) + offset)
}

/// The centre's rectangle looks like a goal: 1 for a width/height ratio within the trusted range,
/// a fall-off of the log of how far outside it is otherwise.
pub fn ratio_confidence(width: f64, height: f64, parameters: &GoalParameters) -> f64 {
    if width <= 0.0 || height <= 0.0 {
        return 0.0;
    }
    let ratio = width / height;
    let outside = if ratio < parameters.min_ratio {
        (parameters.min_ratio / ratio).ln()
    } else if ratio > parameters.max_ratio {
        (ratio / parameters.max_ratio).ln()
    } else {
        0.0
    };
    gaussian_falloff(outside, parameters.ratio_log_sigma)
}

/// The fraction of green probes `probe_offset` below the segment, against the fraction fully
/// trusted; `None` if every probe is off the image.
pub fn green_below_confidence(
    segmentation: &Segmentation,
    start: Point2<Image>,
    end: Point2<Image>,
    down: &Vector2<Image>,
    parameters: &GoalParameters,
) -> Option<f64> {
    let probes = probes_along(start, end, *down * parameters.probe_offset);
    let green = probe_fraction(segmentation, probes, |color| color == FieldColor::Green.index())?;
    Some((green / parameters.green_full_fraction).min(1.0))
}

/// Edge filter 1: neither corner on the image's left or right border, the bottom one off its bottom border.
pub fn clear_of_border(top: &Point2<Image>, bottom: &Point2<Image>, width: usize, height: usize, margin: f64) -> bool {
    let (width, height) = (width as f64, height as f64);
    let clear_sideways = |point: &Point2<Image>| point.x > margin && point.x < width - margin;
    clear_sideways(top) && clear_sideways(bottom) && bottom.y < height - margin
}

/// Whether `point` lies within `margin` (plus the half pixel to its centre) of any image border: what
/// is seen there may go on beyond the image.
pub fn near_border(point: &Point2<Image>, width: usize, height: usize, margin: f64) -> bool {
    let reach = margin + 1.0;
    point.x <= reach || point.y <= reach || point.x >= width as f64 - reach || point.y >= height as f64 - reach
}

/// Edge filter 2: the edge runs along the image's robot-frame vertical.
pub fn verticality_confidence(
    top: &Point2<Image>,
    bottom: &Point2<Image>,
    down: &Vector2<Image>,
    parameters: &GoalParameters,
) -> f64 {
    let along = *bottom - *top;
    if along.norm() < 1e-9 {
        return 0.0;
    }
    gaussian_falloff(along.angle_between(down), parameters.verticality_sigma)
}

/// Edge filter 3: just outside the edge (along `outward`) there is neither goal colour nor a uniform,
/// so the goal ends there rather than behind something in front of it.
pub fn outside_confidence(
    segmentation: &Segmentation,
    top: Point2<Image>,
    bottom: Point2<Image>,
    outward: &Vector2<Image>,
    goal_color: u8,
    parameters: &GoalParameters,
) -> f64 {
    let uniforms = [FieldColor::Red.index(), FieldColor::Blue.index()];
    let clear = probe_fraction(segmentation, probes_along(top, bottom, *outward * parameters.probe_offset), |color| {
        color != goal_color && !uniforms.contains(&color)
    });
    clear.map_or(0.0, |fraction| (fraction / parameters.outside_full_fraction).min(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::segmentation_of;

    fn parameters() -> GoalParameters {
        GoalParameters { probe_offset: 1.0, ..GoalParameters::default() }
    }

    const DOWN: Vector2<Image> = Vector2::new(0.0, 1.0);

    #[test]
    fn a_wide_low_rectangle_is_a_goal_and_a_tall_sliver_is_not() {
        assert_eq!(ratio_confidence(60.0, 30.0, &parameters()), 1.0);
        assert!(ratio_confidence(3.0, 30.0, &parameters()) < 0.1);
        assert!(ratio_confidence(300.0, 10.0, &parameters()) < 0.01);
        assert_eq!(ratio_confidence(0.0, 10.0, &parameters()), 0.0);
    }

    #[test]
    fn green_beneath_counts_the_probe_row_and_off_image_probes_are_unknown() {
        let segmentation = segmentation_of(&["yyyyyy", "yyyyyy", "ggg..."]);
        let (left, right) = (Point2::new(0.5, 1.5), Point2::new(5.5, 1.5));
        let found = green_below_confidence(&segmentation, left, right, &DOWN, &parameters()).unwrap();
        assert!((found - 1.0).abs() < 1e-12, "half the probes green is fully trusted: {found}");
        let strict = GoalParameters { green_full_fraction: 1.0, ..parameters() };
        assert!((green_below_confidence(&segmentation, left, right, &DOWN, &strict).unwrap() - 0.5).abs() < 0.1);
        let (low_left, low_right) = (Point2::new(0.5, 2.5), Point2::new(5.5, 2.5));
        assert!(green_below_confidence(&segmentation, low_left, low_right, &DOWN, &parameters()).is_none());
    }

    #[test]
    fn an_edge_on_the_image_border_is_refused_and_a_leaning_edge_is_doubted() {
        let (top, bottom) = (Point2::new(10.5, 2.5), Point2::new(10.5, 20.5));
        assert!(clear_of_border(&top, &bottom, 40, 30, 1.0));
        assert!(!clear_of_border(&Point2::new(0.5, 2.5), &bottom, 40, 30, 1.0));
        assert!(!clear_of_border(&top, &Point2::new(10.5, 29.5), 40, 30, 1.0));
        assert!(
            near_border(&Point2::new(10.5, 1.5), 40, 30, 1.0) && near_border(&Point2::new(38.5, 10.5), 40, 30, 1.0)
        );
        assert!(!near_border(&top, 40, 30, 1.0));
        assert!((verticality_confidence(&top, &bottom, &DOWN, &parameters()) - 1.0).abs() < 1e-12);
        let leaning = Point2::new(30.5, 20.5);
        assert!(verticality_confidence(&top, &leaning, &DOWN, &parameters()) < 0.05);
    }

    #[test]
    fn an_edge_beside_the_wall_is_trusted_and_one_beside_a_robot_is_not() {
        let beside_wall = segmentation_of(&["wwyyyy", "wwyyyy", "wwyyyy"]);
        let beside_robot = segmentation_of(&["rryyyy", "rryyyy", "rryyyy"]);
        let (top, bottom) = (Point2::new(2.5, 0.5), Point2::new(2.5, 2.5));
        let outward = Vector2::new(-1.0, 0.0);
        let yellow = FieldColor::Yellow.index();
        assert_eq!(outside_confidence(&beside_wall, top, bottom, &outward, yellow, &parameters()), 1.0);
        assert_eq!(outside_confidence(&beside_robot, top, bottom, &outward, yellow, &parameters()), 0.0);
    }
}
