//! Why a paw target cannot be reached.

use cmpack_aibo::Leg;
use thiserror::Error;

/// Which condition of the closed form failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum UnreachableReason {
    /// A coordinate of the target is NaN or infinite.
    NotFinite,
    /// No knee angle gives the shoulder-to-paw distance.
    OutOfReach {
        /// Shoulder-to-target distance, metres.
        distance: f64,
        /// Shortest shoulder-to-paw distance the knee allows, metres.
        min_reach: f64,
        /// Longest, metres.
        max_reach: f64,
    },
    /// The knee fits but no shoulder angle puts the paw at the target's sideways offset.
    SidewaysOffset,
    /// Solutions exist, but each one has a joint outside its limits.
    JointLimits,
}

impl std::fmt::Display for UnreachableReason {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            UnreachableReason::NotFinite => write!(formatter, "a coordinate is not finite"),
            UnreachableReason::OutOfReach { distance, min_reach, max_reach } => write!(
                formatter,
                "it is {distance:.4} m from the shoulder, outside the leg's reach of {min_reach:.4}..{max_reach:.4} m"
            ),
            UnreachableReason::SidewaysOffset => {
                write!(formatter, "no shoulder angle reaches its sideways offset at this leg length")
            }
            UnreachableReason::JointLimits => write!(formatter, "every solution puts a joint outside its limits"),
        }
    }
}

/// An IK target the leg cannot reach.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[error("leg {}: target ({:.4}, {:.4}, {:.4}) m in the body frame is unreachable: {reason}", leg.name(), target[0], target[1], target[2])]
pub struct IkError {
    /// The leg.
    pub leg: Leg,
    /// The paw target in the body frame, metres.
    pub target: [f64; 3],
    /// What failed.
    pub reason: UnreachableReason,
}
