//! The team packet's contents, in SI units and the field frame of the sender's team.

use cmpack_geometry::frames::{Field, Robot};
use cmpack_geometry::nalgebra::Matrix2;
use cmpack_geometry::{Gaussian2, Isometry2};

use crate::Role;

/// What a robot tells its teammates twice a second.
#[derive(Debug, Clone, PartialEq)]
pub struct TeamPacket {
    /// The sender's team number.
    pub team: u8,
    /// The sender's player number, 1 to 4.
    pub player: u8,
    /// Counts the sender's packets, wrapping.
    pub sequence: u16,
    /// When it was sent, match time, seconds.
    pub sent_at: f64,
    /// Where the sender believes it is.
    pub robot_to_field: Isometry2<Robot, Field>,
    /// How sure the sender is of that pose.
    pub pose_uncertainty: PoseUncertainty,
    /// The sender's ball estimate, if it has one.
    pub ball: Option<BallReport>,
    /// True when the sender sees the ball itself.
    pub sees_ball: bool,
    /// True when the sender is the goalie.
    pub goalie: bool,
    /// True while the sender is penalised (off the field): it plays no role for now.
    pub penalised: bool,
    /// The role the sender is playing.
    pub role: Role,
}

/// The uncertainty of a pose estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseUncertainty {
    /// The covariance of the position, field frame, square metres.
    pub position_covariance: Matrix2<f64>,
    /// The variance of the heading, square radians.
    pub heading_variance: f64,
}

/// A sender's ball estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallReport {
    /// Where the ball is, with the covariance, field frame.
    pub position: Gaussian2<Field>,
    /// Seconds since the sender last saw the ball itself (the estimate may have come from teammates since).
    pub seen_ago: f64,
}
