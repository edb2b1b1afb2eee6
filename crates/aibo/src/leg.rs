//! Leg and joint names.

use serde::{Deserialize, Serialize};

/// One of the four legs: left/right, front/hind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Leg {
    /// Left front.
    Lf,
    /// Right front.
    Rf,
    /// Left hind.
    Lh,
    /// Right hind.
    Rh,
}

impl Leg {
    /// All legs in the order the design lists them (and joint-angle files store them).
    pub const ALL: [Leg; 4] = [Leg::Lf, Leg::Rf, Leg::Lh, Leg::Rh];

    /// The short name used in files and on the command line (`lf`, `rf`, `lh`, `rh`).
    pub fn name(self) -> &'static str {
        match self {
            Leg::Lf => "lf",
            Leg::Rf => "rf",
            Leg::Lh => "lh",
            Leg::Rh => "rh",
        }
    }

    /// Parses a short leg name.
    pub fn from_name(name: &str) -> Option<Leg> {
        Leg::ALL.into_iter().find(|leg| leg.name() == name)
    }

    /// True for the front legs.
    pub fn is_front(self) -> bool {
        matches!(self, Leg::Lf | Leg::Rf)
    }

    /// True for the right legs, whose vectors mirror the left ones in y.
    pub fn is_right(self) -> bool {
        matches!(self, Leg::Rf | Leg::Rh)
    }

    /// +1 for left legs, -1 for right legs: the factor on y components and on the shoulder angle.
    pub fn side_sign(self) -> f64 {
        if self.is_right() { -1.0 } else { 1.0 }
    }
}

/// The three joints of a leg, from the body outwards.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LegJoint {
    /// Rotates the leg forward and back about the body's y axis.
    Rotator,
    /// Swings the leg out sideways about its x axis.
    Shoulder,
    /// Bends the lower limb about y.
    Knee,
}

impl LegJoint {
    /// The joints in the order `rotator, shoulder, knee`.
    pub const ALL: [LegJoint; 3] = [LegJoint::Rotator, LegJoint::Shoulder, LegJoint::Knee];

    /// The name used in trace columns (`lf_rotator` ...).
    pub fn name(self) -> &'static str {
        match self {
            LegJoint::Rotator => "rotator",
            LegJoint::Shoulder => "shoulder",
            LegJoint::Knee => "knee",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for leg in Leg::ALL {
            assert_eq!(Leg::from_name(leg.name()), Some(leg));
        }
        assert_eq!(Leg::from_name("xx"), None);
    }

    #[test]
    fn only_right_legs_mirror() {
        assert_eq!(Leg::Lf.side_sign(), 1.0);
        assert_eq!(Leg::Rh.side_sign(), -1.0);
        assert!(Leg::Rf.is_front() && !Leg::Lh.is_front());
    }
}
