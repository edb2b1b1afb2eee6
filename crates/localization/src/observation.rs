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

/// The longest step of odometry a filter takes, metres: no robot crosses more than the field
/// between two updates, and a longer step (a log's glitch) would only overflow the belief.
pub const MAX_ODOMETRY_STEP: f64 = 10.0;

/// True when `odometry` is finite and no longer than [`MAX_ODOMETRY_STEP`].
pub fn is_plausible_step(odometry: &Odometry) -> bool {
    odometry.is_finite() && odometry.x().hypot(odometry.y()) <= MAX_ODOMETRY_STEP
}

/// The longest range a filter takes, metres: many times the field's diagonal; a longer one is a
/// misreading, and the observation is not used.
pub const MAX_LANDMARK_RANGE: f64 = 100.0;

/// The observation's range when it is usable (finite, zero or more, at most
/// [`MAX_LANDMARK_RANGE`]), `Some(None)` when it has none, `None` when the observation is unusable
/// (a bad range or a bearing that is not finite).
pub fn usable_range(observation: &LandmarkObservation) -> Option<Option<f64>> {
    if !observation.bearing.is_finite() {
        return None;
    }
    match observation.range {
        None => Some(None),
        Some(range) if range.is_finite() && (0.0..=MAX_LANDMARK_RANGE).contains(&range) => Some(Some(range)),
        Some(_) => None,
    }
}
