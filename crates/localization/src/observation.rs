//! What localization is told: landmarks seen in a frame, and how the robot moved since the last update.

use cmpack_geometry::Isometry2;
use cmpack_geometry::frames::Robot;

use crate::LandmarkId;

/// One landmark seen: which, how far and in which direction, from the robot-frame origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LandmarkObservation {
    /// Which landmark of the map.
    pub landmark: LandmarkId,
    /// Ground distance from the robot-frame origin, metres, when the vision measured one.
    pub range: Option<f64>,
    /// Direction from the robot's heading, radians, counter-clockwise positive, in (-pi, pi].
    pub bearing: f64,
}

/// The robot frame at the end of a step of motion as a pose in the robot frame at its start:
/// `(dx, dy, dtheta)` in the robot frame, as odometry reports it.
pub type Odometry = Isometry2<Robot, Robot>;
