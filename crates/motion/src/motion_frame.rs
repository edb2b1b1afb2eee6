//! What motion puts out every 8 ms.

use cmpack_geometry::Isometry2;
use cmpack_geometry::frames::Body;
use serde::{Deserialize, Serialize};

use crate::body_posture::BodyPosture;
use crate::ik_error::IkError;
use crate::leg_angles::BodyLegAngles;

/// The head joints a motion script may drive, radians.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct HeadAngles {
    /// Tilt, positive looks up.
    pub tilt: f64,
    /// Pan, positive looks left.
    pub pan: f64,
    /// Roll about the head's forward axis.
    pub roll: f64,
}

impl HeadAngles {
    /// `self + (other - self) * fraction`, joint by joint.
    pub fn lerp(self, other: HeadAngles, fraction: f64) -> HeadAngles {
        let mix = |from: f64, to: f64| from + (to - from) * fraction;
        HeadAngles { tilt: mix(self.tilt, other.tilt), pan: mix(self.pan, other.pan), roll: mix(self.roll, other.roll) }
    }
}

/// One output frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionFrame {
    /// Simulation time at the end of the frame, seconds.
    pub time: f64,
    /// The 12 leg joint angles, ordered like `Leg::ALL`.
    pub leg_angles: BodyLegAngles,
    /// Head joints when the motion drives the head (kicks), `None` when behaviour does.
    pub head: Option<HeadAngles>,
    /// The body's motion during the frame: its level frame (ground under the body centre) at the
    /// end of the frame, as a pose in that frame at the start.
    pub odometry: Isometry2<Body, Body>,
    /// Body height and pitch at the end of the frame, for the camera chain.
    pub posture: BodyPosture,
    /// Which legs are in the air, ordered like `Leg::ALL`.
    pub legs_in_air: [bool; 4],
    /// Legs whose target was unreachable this frame (they keep their previous angles).
    pub unreachable: [Option<IkError>; 4],
}
