//! What the camera chain takes in: the body's posture over the ground and the three head angles,
//! the latter checked against the joint limits where they come in.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::{HeadGeometry, JointLimitError};

/// Body-centre height of the default walk stance, metres: that of the shipped trot parameters,
/// which cmpack-motion's tests keep equal to this.
pub const DEFAULT_STANCE_BODY_HEIGHT: f64 = 0.115;

/// Body pitch of the default walk stance, radians, positive nose down: that of the shipped trot
/// parameters, which cmpack-motion's tests keep equal to this.
pub const DEFAULT_STANCE_BODY_ANGLE: f64 = 0.05;

/// How the body stands: height of the body centre above the ground and body pitch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BodyPosture {
    height: f64,
    angle: f64,
}

/// A body posture that cannot be.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PostureError {
    /// The height is not a positive, finite number of metres.
    #[error("body height = {0} m must be positive and finite")]
    Height(f64),
    /// The pitch is not finite or not less than a quarter turn either way.
    #[error("body angle = {0} rad must be finite and within (-pi/2, pi/2)")]
    Angle(f64),
}

impl BodyPosture {
    /// A posture from the body-centre height (metres) and pitch (radians, positive nose down).
    pub fn new(height: f64, angle: f64) -> Result<Self, PostureError> {
        if !(height.is_finite() && height > 0.0) {
            return Err(PostureError::Height(height));
        }
        if !(angle.is_finite() && angle.abs() < std::f64::consts::FRAC_PI_2) {
            return Err(PostureError::Angle(angle));
        }
        Ok(Self { height, angle })
    }

    /// Height of the body centre above the ground, metres.
    pub fn height(&self) -> f64 {
        self.height
    }

    /// Body pitch, radians, positive nose down.
    pub fn angle(&self) -> f64 {
        self.angle
    }
}

impl Default for BodyPosture {
    /// The default trot stance ([`DEFAULT_STANCE_BODY_HEIGHT`], [`DEFAULT_STANCE_BODY_ANGLE`]).
    fn default() -> Self {
        Self { height: DEFAULT_STANCE_BODY_HEIGHT, angle: DEFAULT_STANCE_BODY_ANGLE }
    }
}

/// Head tilt (positive looks up), pan (positive looks left) and roll, radians, within the joint limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HeadAngles {
    tilt: f64,
    pan: f64,
    roll: f64,
}

impl HeadAngles {
    /// Head angles, each checked against `head`'s limits; the error names the joint.
    pub fn new(tilt: f64, pan: f64, roll: f64, head: &HeadGeometry) -> Result<Self, JointLimitError> {
        Ok(Self {
            tilt: head.tilt.check("head tilt", tilt)?,
            pan: head.pan.check("head pan", pan)?,
            roll: head.roll.check("head roll", roll)?,
        })
    }

    /// The allowed head angles nearest these (each joint clamped into its range).
    pub fn clamped(tilt: f64, pan: f64, roll: f64, head: &HeadGeometry) -> Self {
        Self { tilt: head.tilt.clamp(tilt), pan: head.pan.clamp(pan), roll: head.roll.clamp(roll) }
    }

    /// The head held level: tilt equal to the body pitch, so the optical axis is horizontal, no pan or roll.
    pub fn level(posture: &BodyPosture, head: &HeadGeometry) -> Result<Self, JointLimitError> {
        Self::new(posture.angle(), 0.0, 0.0, head)
    }

    /// Tilt, radians, positive looks up.
    pub fn tilt(&self) -> f64 {
        self.tilt
    }

    /// Pan, radians, positive looks left.
    pub fn pan(&self) -> f64 {
        self.pan
    }

    /// Roll, radians, right-handed about the head's forward axis.
    pub fn roll(&self) -> f64 {
        self.roll
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_beyond_the_limits_are_refused_naming_the_joint() {
        let head = HeadGeometry::default();
        assert!(HeadAngles::new(0.5, 1.5, -0.4, &head).is_ok());
        let error = HeadAngles::new(0.0, 1.6, 0.0, &head).unwrap_err();
        assert_eq!(error.joint, "head pan");
        let error = HeadAngles::new(0.0, 0.0, f64::NAN, &head).unwrap_err();
        assert_eq!(error.joint, "head roll");
        let clamped = HeadAngles::clamped(2.0, -3.0, 0.1, &head);
        assert_eq!((clamped.tilt(), clamped.pan(), clamped.roll()), (head.tilt.max, head.pan.min, 0.1));
    }

    #[test]
    fn postures_must_be_possible_and_the_default_is_the_stance() {
        assert!(BodyPosture::new(0.0, 0.0).is_err());
        assert!(BodyPosture::new(0.1, 2.0).is_err());
        assert_eq!(BodyPosture::default().height(), DEFAULT_STANCE_BODY_HEIGHT);
    }
}
