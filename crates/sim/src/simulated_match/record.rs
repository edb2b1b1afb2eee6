//! What a match leaves: at 25 Hz the truth (the ball, every robot's pose and whether it is
//! penalised) beside each robot's belief (its pose and its ball), and the referee's calls.

use serde::Serialize;

use crate::referee::{RefereeEvent, TeamSide};

/// One robot in one recorded frame (home field frame: metres, radians).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RobotFrame {
    /// Its team.
    pub team: TeamSide,
    /// Its player number.
    pub player: u8,
    /// Where it truly is.
    pub x: f64,
    /// See `x`.
    pub y: f64,
    /// Where it truly faces.
    pub theta: f64,
    /// True while it is penalised (off the field).
    pub penalised: bool,
    /// Where it believes it is: x, y, theta.
    pub believed: [f64; 3],
    /// Where it believes the ball is, if it has a belief.
    pub believed_ball: Option<[f64; 2]>,
    /// True when it saw the ball itself in this frame's last tenth of a second.
    pub sees_ball: bool,
}

/// One recorded frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MatchFrame {
    /// Match time, seconds.
    pub t: f64,
    /// The ball, home field frame.
    pub ball: [f64; 2],
    /// Every robot, in the match's order.
    pub robots: Vec<RobotFrame>,
}

/// The whole record of a match.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct MatchRecord {
    /// The frames, 25 a second.
    pub frames: Vec<MatchFrame>,
    /// The referee's calls.
    pub events: Vec<RefereeEvent>,
}
