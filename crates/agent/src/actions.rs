//! What a robot's software asks for each motion frame: a motion, where to point the head, and now
//! and then a team packet for its teammates.

use cmpack_aibo::HeadAngles;
use cmpack_motion::MotionRequest;

/// What the software asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct Actions {
    /// The motion request.
    pub motion: MotionRequest,
    /// Where the head should point (used while no motion script drives the head).
    pub head: HeadAngles,
    /// A team packet's bytes to broadcast to the teammates, when one is due.
    pub message: Option<Vec<u8>>,
}
