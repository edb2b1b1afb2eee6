//! What a match leaves, 25 times a second: the truth (the ball, who holds it, every robot's pose,
//! posture and whether it is penalised) beside each robot's belief (its pose and its ball with
//! their covariances, its radial model five times a second), what its behaviour says it is doing
//! and a supporter's plan; the team messages sent; the
//! referee's calls. Home field frame, metres, radians, seconds of match time; lengths and angles
//! kept to a ten-thousandth, variances to a ten-billionth (what a replay needs, and it stays small).

use cmpack_behavior::TeamPacket;
use cmpack_geometry::nalgebra::Matrix2;
use serde::{Deserialize, Serialize};

use crate::referee::{RefereeEvent, TeamSide};
use crate::simulated_match::{CameraFrame, RadialRecord, SupportRecord, point_to_home, team_to_home};

/// Lengths (metres) and angles (radians) are recorded in steps of one over this.
pub const RECORD_LENGTH_STEPS: f64 = 1e4;
/// Variances (square metres or radians) are recorded in steps of one over this.
pub const RECORD_VARIANCE_STEPS: f64 = 1e10;

/// A length or angle as the record keeps it (divided by the exact step count, so that it reads
/// back as the short decimal it is).
pub fn recorded_length(value: f64) -> f64 {
    (value * RECORD_LENGTH_STEPS).round() / RECORD_LENGTH_STEPS
}

/// A covariance matrix as the record keeps it: xx, xy, yy.
pub fn recorded_covariance(covariance: &Matrix2<f64>) -> [f64; 3] {
    [covariance[(0, 0)], covariance[(0, 1)], covariance[(1, 1)]].map(recorded_variance)
}

/// A variance as the record keeps it.
pub fn recorded_variance(value: f64) -> f64 {
    (value * RECORD_VARIANCE_STEPS).round() / RECORD_VARIANCE_STEPS
}

/// A robot of the match: its team and player number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct PlayerId {
    /// Its team.
    pub team: TeamSide,
    /// Its player number, 1 (the goalie) to 4.
    pub player: u8,
}

/// How a robot stands and where its head points (metres, radians).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PostureFrame {
    /// Height of the body centre above the ground.
    pub body_height: f64,
    /// Pitch of the body (positive nose down).
    pub body_pitch: f64,
    /// Head tilt (positive looks up).
    pub head_tilt: f64,
    /// Head pan (positive looks left).
    pub head_pan: f64,
    /// Head roll.
    pub head_roll: f64,
}

/// Where a robot believes it is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoseBelief {
    /// x, y, theta.
    pub pose: [f64; 3],
    /// The position's covariance: xx, xy, yy, square metres.
    pub position_covariance: [f64; 3],
    /// The heading's variance, square radians.
    pub heading_variance: f64,
}

/// Where a robot believes the ball is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BallBelief {
    /// x, y.
    pub position: [f64; 2],
    /// Its covariance: xx, xy, yy, square metres.
    pub covariance: [f64; 3],
}

/// Who a robot is and where it truly is in one recorded frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RobotTruth {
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
}

/// One robot in one recorded frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotFrame {
    /// Who it is and where it truly is (its fields written beside the others).
    #[serde(flatten)]
    pub truth: RobotTruth,
    /// Its body and head.
    pub posture: PostureFrame,
    /// Where it believes it is, if it has a belief yet.
    pub belief: Option<PoseBelief>,
    /// Where it believes the ball is, if it has a belief.
    pub ball_belief: Option<BallBelief>,
    /// True when it saw the ball itself in this frame's last tenth of a second.
    pub sees_ball: bool,
    /// What its behaviour says it is doing (its role or state).
    pub role: String,
    /// The supporter's plan it followed, when it played a supporter (left out otherwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support: Option<SupportRecord>,
    /// Its radial model, on every [`RADIAL_RECORD_EVERY`](crate::simulated_match::RADIAL_RECORD_EVERY)th frame (left out on the others).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radial: Option<RadialRecord>,
}

/// A team message as it was sent (the network may lose it or deliver it late).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SentMessage {
    /// When it was sent.
    pub t: f64,
    /// Who sent it.
    pub from: PlayerId,
    /// Where the sender believed it was: x, y, theta.
    pub pose: [f64; 3],
    /// Where the sender believed the ball was, if it had a belief.
    pub ball: Option<[f64; 2]>,
    /// True when the sender saw the ball itself.
    pub sees_ball: bool,
}

impl SentMessage {
    /// The record of `message`, sent at `t` by `from`, its contents turned into the home frame.
    pub fn new(t: f64, from: PlayerId, message: &TeamPacket) -> Self {
        let pose = team_to_home(from.team) * message.robot_to_field;
        let ball = message.ball.map(|ball| point_to_home(from.team, ball.position.mean));
        Self {
            t,
            from,
            pose: [pose.x(), pose.y(), pose.theta()].map(recorded_length),
            ball: ball.map(|ball| [ball.x, ball.y].map(recorded_length)),
            sees_ball: message.sees_ball,
        }
    }
}

/// One recorded frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MatchFrame {
    /// Match time, seconds.
    pub t: f64,
    /// The ball.
    pub ball: [f64; 2],
    /// The robot holding the ball, if one does.
    pub ball_held_by: Option<PlayerId>,
    /// Every robot, in the match's order.
    pub robots: Vec<RobotFrame>,
}

/// The whole record of a match.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct MatchRecord {
    /// The frames, 25 a second.
    pub frames: Vec<MatchFrame>,
    /// The team messages sent, in the order they were sent.
    pub messages: Vec<SentMessage>,
    /// The referee's calls.
    pub events: Vec<RefereeEvent>,
    /// The recorded robot's camera frames, if the match records a camera.
    pub camera: Vec<CameraFrame>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recorded_values_are_the_nearest_step_and_print_short() {
        assert_eq!(recorded_length(-2.05000000001).to_string(), "-2.05");
        assert_eq!(recorded_length(0.123456), 0.1235);
        assert_eq!(recorded_variance(2.5e-6 + 1e-12), 2.5e-6);
        let covariance = Matrix2::new(1e-4, -2e-5, -2e-5, 3e-4);
        assert_eq!(recorded_covariance(&covariance), [1e-4, -2e-5, 3e-4]);
    }
}
