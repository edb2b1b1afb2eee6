//! A planar pose `(x, y, theta)`: where a frame sits in a parent frame.

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

use crate::normalize_angle;

/// The pose of a child frame in a parent frame: its origin `(x, y)` in metres and the heading
/// `theta` of its +x axis in radians, counter-clockwise positive, normalised to (-pi, pi].
/// A robot's pose in the field frame is `robot_to_field`: it maps robot-frame points to field-frame points.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Pose2 {
    /// Origin x in the parent frame, metres.
    pub x: f64,
    /// Origin y in the parent frame, metres.
    pub y: f64,
    /// Heading of the child's +x axis in the parent frame, radians.
    pub theta: f64,
}

impl Pose2 {
    /// A pose with its heading normalised.
    pub fn new(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta: normalize_angle(theta) }
    }

    /// The origin as a point in the parent frame.
    pub fn translation(&self) -> Point2<f64> {
        Point2::new(self.x, self.y)
    }

    /// Maps a point given in this pose's frame into the parent frame.
    pub fn transform_point(&self, point_in_child: Point2<f64>) -> Point2<f64> {
        self.translation() + self.rotate_vector(point_in_child.coords)
    }

    /// Rotates a direction given in this pose's frame into the parent frame.
    pub fn rotate_vector(&self, vector_in_child: Vector2<f64>) -> Vector2<f64> {
        let (sin, cos) = self.theta.sin_cos();
        Vector2::new(
            cos * vector_in_child.x - sin * vector_in_child.y,
            sin * vector_in_child.x + cos * vector_in_child.y,
        )
    }

    /// The parent's pose in this pose's frame, so that `p.inverse().compose(&p)` is the identity.
    pub fn inverse(&self) -> Pose2 {
        let back = Pose2::new(0.0, 0.0, -self.theta).rotate_vector(-self.translation().coords);
        Pose2::new(back.x, back.y, -self.theta)
    }

    /// `self * child`: the pose of `child` (given in this pose's frame) in the parent frame.
    pub fn compose(&self, child: &Pose2) -> Pose2 {
        let origin = self.transform_point(child.translation());
        Pose2::new(origin.x, origin.y, self.theta + child.theta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn a_robot_facing_left_sees_its_forward_point_to_the_left() {
        let robot_to_field = Pose2::new(1.0, 0.0, FRAC_PI_2);
        let ahead_in_field = robot_to_field.transform_point(Point2::new(0.5, 0.0));
        assert!((ahead_in_field - Point2::new(1.0, 0.5)).norm() < 1e-12);
    }

    proptest! {
        #[test]
        fn inverse_undoes_compose(x in -3.0f64..3.0, y in -3.0f64..3.0, theta in -4.0f64..4.0) {
            let pose = Pose2::new(x, y, theta);
            let identity = pose.inverse().compose(&pose);
            prop_assert!(identity.x.abs() < 1e-9 && identity.y.abs() < 1e-9 && identity.theta.abs() < 1e-9);
        }
    }
}
