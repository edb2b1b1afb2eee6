//! An object seen from the robot, placed on the field: the vision's range and bearing noise turned
//! into a Gaussian in the field frame, widened by how unsure the robot is of its own pose.

use cmpack_geometry::frames::{Field, Robot};
use cmpack_geometry::{Gaussian2, Point2};
use cmpack_localization::{DistanceDeviation, PoseEstimate};
use nalgebra::Vector2;

/// Where an object seen at `point_in_robot` is on the field, as a Gaussian: `range` and `bearing`
/// give the vision's deviations along and across the line of sight; the robot's position
/// covariance adds, and its heading variance swings the point sideways by its distance.
pub fn sighting_in_field(
    point_in_robot: Point2<Robot>,
    range: &DistanceDeviation,
    bearing: &DistanceDeviation,
    robot: &PoseEstimate,
) -> Gaussian2<Field> {
    let robot_to_field = robot.robot_to_field();
    let in_field = robot_to_field * point_in_robot;
    let distance = point_in_robot.coords().norm();
    let sight = robot_to_field.rotate(point_in_robot.coords());
    let seen = Gaussian2::<Field>::with_axes(
        in_field,
        sight.angle(),
        range.at(distance),
        bearing.at(distance) * distance.max(0.01),
    );
    let swing = Vector2::new(-sight.y, sight.x);
    Gaussian2::new(
        in_field,
        seen.covariance + robot.position.covariance + swing * swing.transpose() * robot.heading_variance,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::Vector2 as FramedVector2;

    #[test]
    fn a_ball_ahead_of_a_robot_facing_left_lies_to_its_left_on_the_field_stretched_along_the_sight() {
        let robot = PoseEstimate {
            position: Gaussian2::isotropic(Point2::new(1.0, 0.0), 1e-6),
            heading: std::f64::consts::FRAC_PI_2,
            heading_variance: 1e-9,
        };
        let range = DistanceDeviation::linear(0.1, 0.0);
        let bearing = DistanceDeviation::linear(0.01, 0.0);
        let ball = sighting_in_field(Point2::new(2.0, 0.0), &range, &bearing, &robot);
        assert!(ball.mean.distance(&Point2::new(1.0, 2.0)) < 1e-12);
        let along_y = ball.variance_along(&FramedVector2::new(0.0, 1.0));
        let along_x = ball.variance_along(&FramedVector2::new(1.0, 0.0));
        assert!((along_y - 0.01).abs() < 1e-5 && (along_x - 0.0004).abs() < 1e-5, "{along_x} {along_y}");
        let unsure = PoseEstimate { heading_variance: 0.01, ..robot };
        let swung = sighting_in_field(Point2::new(2.0, 0.0), &range, &bearing, &unsure);
        assert!(swung.variance_along(&FramedVector2::new(1.0, 0.0)) > 0.04);
    }
}
