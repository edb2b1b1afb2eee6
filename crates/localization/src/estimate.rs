//! What a localizer believes: the most probable pose, and how uncertain it is.

use cmpack_geometry::frames::{Field, Robot};
use cmpack_geometry::{Gaussian2, Isometry2};

use crate::{LandmarkObservation, Odometry};

/// A pose estimate: a Gaussian over position and a heading with its variance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseEstimate {
    /// The position, field frame, with its covariance.
    pub position: Gaussian2<Field>,
    /// The most probable heading, radians in (-pi, pi].
    pub heading: f64,
    /// The heading's variance, square radians.
    pub heading_variance: f64,
}

impl PoseEstimate {
    /// The most probable pose, as the transform from the robot frame to the field frame.
    pub fn robot_to_field(&self) -> Isometry2<Robot, Field> {
        Isometry2::from_origin_and_heading(self.position.mean, self.heading)
    }
}

/// A filter that keeps a pose estimate from odometry and landmark observations.
pub trait Localizer {
    /// Moves the belief by one step of odometry.
    fn motion_update(&mut self, odometry: &Odometry);

    /// Takes in the landmarks seen in one camera frame.
    fn sensor_update(&mut self, observations: &[LandmarkObservation]);

    /// The current belief.
    fn estimate(&self) -> PoseEstimate;
}
