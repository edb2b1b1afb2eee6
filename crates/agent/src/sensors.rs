//! What a robot's software is given each 8 ms motion frame: the time, a camera frame (or modelled
//! percepts) when the camera took one, what the motion system reports of the body, the team
//! messages that arrived, and what the referee says.

use cmpack_aibo::{BodyPosture, HeadAngles};
use cmpack_behavior::GameState;
use cmpack_geometry::Isometry2;
use cmpack_geometry::frames::Body;
use cmpack_motion::MotionStateKind;
use cmpack_vision::YuvImage;
use cmpack_vision::objects::Percepts;

/// What the camera gave this frame.
#[derive(Debug, Clone, Copy)]
pub enum CameraInput<'a> {
    /// A camera frame, to be run through the whole vision.
    Frame(&'a YuvImage),
    /// What the vision would have reported (modelled perception); the agent cannot tell the difference.
    Percepts(&'a Percepts),
}

/// Everything the robot's software is given in one motion frame.
#[derive(Debug, Clone)]
pub struct Sensors<'a> {
    /// Match time, seconds.
    pub time: f64,
    /// The camera's input, on the frames the camera runs (25 Hz); `None` on the others.
    pub camera: Option<CameraInput<'a>>,
    /// How the body stands now (from the motion system), for the camera chain.
    pub posture: BodyPosture,
    /// Where the head is now (the joint angles the motion system reports).
    pub head: HeadAngles,
    /// The body's level frame at the end of the last motion frame in that at its start.
    pub body_odometry: Isometry2<Body, Body>,
    /// What the motion system is doing.
    pub motion_state: MotionStateKind,
    /// Team packets' bytes that arrived since the last frame, as the radio took them in (they may
    /// be damaged, foreign or not team packets at all).
    pub messages: &'a [Vec<u8>],
    /// The referee's state.
    pub game_state: GameState,
    /// True while this robot is penalised (taken off the field).
    pub penalised: bool,
}
