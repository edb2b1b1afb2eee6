//! The CMPack'02 report's constraints (its Figure 8): a range puts the robot on a circle around the
//! landmark, a bearing on a line through it; each is stood in for by a Gaussian that touches the
//! constraint where it comes nearest the prior's mean, narrow across it and long along it. A
//! bearing and the most probable position together imply a heading.

use cmpack_geometry::frames::Field;
use cmpack_geometry::{Gaussian2, Point2, Vector2, normalize_angle};

/// The range constraint: the circle of radius `range` around `landmark`, as a Gaussian tangent to it
/// at the point nearest `prior_mean`, `across` deep and `along` long. `away_if_at_landmark` is the
/// direction from the landmark to the robot to use when the prior mean is on the landmark itself.
pub fn range_constraint(
    landmark: Point2<Field>,
    range: f64,
    prior_mean: Point2<Field>,
    away_if_at_landmark: Vector2<Field>,
    across: f64,
    along: f64,
) -> Gaussian2<Field> {
    let away = (prior_mean - landmark).try_normalize(1e-9).unwrap_or(away_if_at_landmark);
    let touching = landmark + away * range;
    Gaussian2::with_axes(touching, away.angle() + std::f64::consts::FRAC_PI_2, along, across)
}

/// Where the bearing line comes nearest `prior_mean`, and how far that is from the landmark: the
/// robot sees the landmark in the field-frame direction `sight_angle`, so it stands on the half-line
/// from the landmark pointing back along `-sight_angle`.
pub fn nearest_on_sight_line(
    landmark: Point2<Field>,
    sight_angle: f64,
    prior_mean: Point2<Field>,
) -> (Point2<Field>, f64) {
    let back = Vector2::new(-sight_angle.cos(), -sight_angle.sin());
    let distance = (prior_mean - landmark).dot(&back).max(0.0);
    (landmark + back * distance, distance)
}

/// The bearing constraint: the sight line as a Gaussian through `nearest` (see
/// [`nearest_on_sight_line`]), `across` thick and `along` long.
pub fn bearing_constraint(nearest: Point2<Field>, sight_angle: f64, across: f64, along: f64) -> Gaussian2<Field> {
    Gaussian2::with_axes(nearest, sight_angle, along, across)
}

/// The heading a robot at `position` must have to see `landmark` at `bearing`, in (-pi, pi].
pub fn implied_heading(landmark: Point2<Field>, position: Point2<Field>, bearing: f64) -> f64 {
    normalize_angle((landmark - position).angle() - bearing)
}

/// The bearing at which a robot at `position` facing `heading` sees `landmark`, in (-pi, pi].
pub fn predicted_bearing(landmark: Point2<Field>, position: Point2<Field>, heading: f64) -> f64 {
    normalize_angle((landmark - position).angle() - heading)
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::angle_difference;

    #[test]
    fn the_range_constraint_touches_the_circle_nearest_the_prior_and_lies_along_it() {
        let landmark = Point2::new(1.0, 1.5);
        let constraint = range_constraint(landmark, 1.0, Point2::new(1.0, -1.0), Vector2::new(1.0, 0.0), 0.05, 2.0);
        assert!(constraint.mean.distance(&Point2::new(1.0, 0.5)) < 1e-12);
        let axes = constraint.ellipse_axes();
        assert!((axes.major_deviation - 2.0).abs() < 1e-12 && (axes.minor_deviation - 0.05).abs() < 1e-12);
        assert!(axes.major_angle.abs() < 1e-12, "the circle's tangent at its bottom runs along x");
        let on_landmark = range_constraint(landmark, 1.0, landmark, Vector2::new(-1.0, 0.0), 0.05, 2.0);
        assert!(on_landmark.mean.distance(&Point2::new(0.0, 1.5)) < 1e-12);
    }

    #[test]
    fn the_bearing_line_runs_back_from_the_landmark_along_the_sight_direction() {
        let landmark = Point2::new(2.0, 0.0);
        let (nearest, distance) = nearest_on_sight_line(landmark, 0.0, Point2::new(0.5, 0.3));
        assert!(nearest.distance(&Point2::new(0.5, 0.0)) < 1e-12 && (distance - 1.5).abs() < 1e-12);
        let (nearest, distance) = nearest_on_sight_line(landmark, 0.0, Point2::new(2.5, 0.3));
        assert!(nearest.distance(&landmark) < 1e-12 && distance == 0.0, "the line stops at the landmark");
        let axes = bearing_constraint(nearest, 0.3, 0.01, 1.0).ellipse_axes();
        assert!((axes.major_angle - 0.3).abs() < 1e-12);
    }

    #[test]
    fn implied_heading_and_predicted_bearing_undo_each_other() {
        let (landmark, position) = (Point2::new(-2.2, 0.3), Point2::new(0.4, -1.0));
        for heading in [-3.0, -0.5, 0.0, 2.9] {
            let bearing = predicted_bearing(landmark, position, heading);
            assert!(angle_difference(implied_heading(landmark, position, bearing), heading).abs() < 1e-12);
        }
    }
}
