//! The three joint angles of one leg, and of all four.

use cmpack_aibo::LegJoint;
use serde::{Deserialize, Serialize};

/// One leg's joint angles (rotator, shoulder, knee), radians, with the design's sign conventions
/// (the same angles move a left and a right leg alike).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LegAngles {
    /// Rotator: swings the leg forward and back about the body's y axis.
    pub rotator: f64,
    /// Shoulder: swings the leg out sideways.
    pub shoulder: f64,
    /// Knee: bends the lower limb.
    pub knee: f64,
}

impl LegAngles {
    /// Angles from `[rotator, shoulder, knee]`.
    pub fn from_array([rotator, shoulder, knee]: [f64; 3]) -> Self {
        Self { rotator, shoulder, knee }
    }

    /// `[rotator, shoulder, knee]`.
    pub fn to_array(self) -> [f64; 3] {
        [self.rotator, self.shoulder, self.knee]
    }

    /// The angle of one joint.
    pub fn joint(self, joint: LegJoint) -> f64 {
        match joint {
            LegJoint::Rotator => self.rotator,
            LegJoint::Shoulder => self.shoulder,
            LegJoint::Knee => self.knee,
        }
    }

    /// Sum of squared joint differences: how far apart two configurations are.
    pub fn squared_distance(self, other: LegAngles) -> f64 {
        let (a, s, k) = (self.rotator - other.rotator, self.shoulder - other.shoulder, self.knee - other.knee);
        a * a + s * s + k * k
    }

    /// `self + (other - self) * fraction`, joint by joint.
    pub fn lerp(self, other: LegAngles, fraction: f64) -> LegAngles {
        let mix = |from: f64, to: f64| from + (to - from) * fraction;
        LegAngles {
            rotator: mix(self.rotator, other.rotator),
            shoulder: mix(self.shoulder, other.shoulder),
            knee: mix(self.knee, other.knee),
        }
    }
}

/// The 12 leg joint angles, indexed by leg in the order of [`Leg::ALL`] (`lf, rf, lh, rh`).
pub type BodyLegAngles = [LegAngles; 4];
