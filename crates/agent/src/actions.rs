//! What a robot's software asks for each motion frame: a motion, where to point the head, and now
//! and then a message to its teammates.

use cmpack_aibo::HeadAngles;
use cmpack_geometry::frames::{Field, Robot};
use cmpack_geometry::{Gaussian2, Isometry2};
use cmpack_motion::MotionRequest;

/// What a robot tells its teammates about itself and the ball (the CMPack'02 report, section 4.1).
#[derive(Debug, Clone, PartialEq)]
pub struct TeamMessage {
    /// The sender's player number.
    pub player: u8,
    /// When it was sent, match time, seconds.
    pub sent_at: f64,
    /// Where the sender believes it is.
    pub robot_to_field: Isometry2<Robot, Field>,
    /// The sender's ball estimate, if it has one.
    pub ball: Option<Gaussian2<Field>>,
    /// True when the sender sees the ball itself.
    pub sees_ball: bool,
    /// True when the sender is the goalie.
    pub goalie: bool,
}

/// What the software asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct Actions {
    /// The motion request.
    pub motion: MotionRequest,
    /// Where the head should point (used while no motion script drives the head).
    pub head: HeadAngles,
    /// A message to the teammates, when one is due.
    pub message: Option<TeamMessage>,
}
