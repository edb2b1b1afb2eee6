//! The frames as the page reads them: quantised numbers in little-endian typed arrays, about 300
//! bytes a frame for eight robots (a 2 x 10 min match in about 9 MB; the page carries them
//! packed, see [`crate::pack`]).
//!
//! Layout, for `F` frames and `R` robots:
//! - `F` x i32: each frame's match time, milliseconds;
//! - `F` x 2 x i16: the ball's x and y, millimetres;
//! - `F` x `R` x [`ROBOT_CHANNELS`] x i16: per frame, per robot in the header's order, the channels
//!   of [`RobotChannel`] in order.
//!
//! Lengths are millimetres, angles 1e-4 rad, correlations 1e-4, all clamped to the i16 range; a
//! belief that is absent has its flag clear and zeros in its channels.

use cmpack_sim::simulated_match::{MatchFrame, PlayerId, RobotFrame};

use crate::ViewError;

/// One robot's numbers in a frame, in the order the tracks store them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RobotChannel {
    /// True x, mm.
    X,
    /// True y, mm.
    Y,
    /// True heading, 1e-4 rad.
    Theta,
    /// Believed x, mm.
    BeliefX,
    /// Believed y, mm.
    BeliefY,
    /// Believed heading, 1e-4 rad.
    BeliefTheta,
    /// Deviation of the believed x, mm.
    BeliefDeviationX,
    /// Deviation of the believed y, mm.
    BeliefDeviationY,
    /// Correlation of the believed x and y, 1e-4.
    BeliefCorrelation,
    /// Deviation of the believed heading, 1e-4 rad.
    BeliefDeviationTheta,
    /// Believed ball x, mm.
    BallX,
    /// Believed ball y, mm.
    BallY,
    /// Deviation of the believed ball's x, mm.
    BallDeviationX,
    /// Deviation of the believed ball's y, mm.
    BallDeviationY,
    /// Correlation of the believed ball's x and y, 1e-4.
    BallCorrelation,
    /// The head's pan, 1e-4 rad (positive looks left).
    HeadPan,
    /// Where the supporter's plan leads: x, mm.
    SupportTargetX,
    /// Where the supporter's plan leads: y, mm.
    SupportTargetY,
    /// The number of the plan's sampled field (crate::support_fields), as u16 bits; u16::MAX for none.
    SupportField,
    /// Index of the robot's role in the page's list of role names.
    Role,
    /// The bits of [`RobotFlag`].
    Flags,
}

/// Channels a robot has in each frame.
pub const ROBOT_CHANNELS: usize = RobotChannel::Flags as usize + 1;

impl RobotChannel {
    /// Every channel, in the order the tracks store them.
    pub const ALL: [RobotChannel; ROBOT_CHANNELS] = [
        RobotChannel::X,
        RobotChannel::Y,
        RobotChannel::Theta,
        RobotChannel::BeliefX,
        RobotChannel::BeliefY,
        RobotChannel::BeliefTheta,
        RobotChannel::BeliefDeviationX,
        RobotChannel::BeliefDeviationY,
        RobotChannel::BeliefCorrelation,
        RobotChannel::BeliefDeviationTheta,
        RobotChannel::BallX,
        RobotChannel::BallY,
        RobotChannel::BallDeviationX,
        RobotChannel::BallDeviationY,
        RobotChannel::BallCorrelation,
        RobotChannel::HeadPan,
        RobotChannel::SupportTargetX,
        RobotChannel::SupportTargetY,
        RobotChannel::SupportField,
        RobotChannel::Role,
        RobotChannel::Flags,
    ];

    /// The name the page's script knows the channel by.
    pub fn name(self) -> &'static str {
        match self {
            RobotChannel::X => "x",
            RobotChannel::Y => "y",
            RobotChannel::Theta => "theta",
            RobotChannel::BeliefX => "belief_x",
            RobotChannel::BeliefY => "belief_y",
            RobotChannel::BeliefTheta => "belief_theta",
            RobotChannel::BeliefDeviationX => "belief_deviation_x",
            RobotChannel::BeliefDeviationY => "belief_deviation_y",
            RobotChannel::BeliefCorrelation => "belief_correlation",
            RobotChannel::BeliefDeviationTheta => "belief_deviation_theta",
            RobotChannel::BallX => "ball_x",
            RobotChannel::BallY => "ball_y",
            RobotChannel::BallDeviationX => "ball_deviation_x",
            RobotChannel::BallDeviationY => "ball_deviation_y",
            RobotChannel::BallCorrelation => "ball_correlation",
            RobotChannel::HeadPan => "head_pan",
            RobotChannel::SupportTargetX => "support_target_x",
            RobotChannel::SupportTargetY => "support_target_y",
            RobotChannel::SupportField => "support_field",
            RobotChannel::Role => "role",
            RobotChannel::Flags => "flags",
        }
    }
}

/// The bits of a robot's [`RobotChannel::Flags`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RobotFlag {
    /// Penalised, off the field.
    Penalised = 1,
    /// Saw the ball itself in the frame's last tenth of a second.
    SeesBall = 2,
    /// Has a pose belief (the belief channels hold it).
    HasBelief = 4,
    /// Has a ball belief (the ball channels hold it).
    HasBallBelief = 8,
    /// Holds the ball.
    HoldsBall = 16,
    /// Follows a supporter's plan (the support channels hold it).
    Supports = 32,
}

impl RobotFlag {
    /// Every flag.
    pub const ALL: [RobotFlag; 6] = [
        RobotFlag::Penalised,
        RobotFlag::SeesBall,
        RobotFlag::HasBelief,
        RobotFlag::HasBallBelief,
        RobotFlag::HoldsBall,
        RobotFlag::Supports,
    ];

    /// The name the page's script knows the flag by.
    pub fn name(self) -> &'static str {
        match self {
            RobotFlag::Penalised => "penalised",
            RobotFlag::SeesBall => "sees_ball",
            RobotFlag::HasBelief => "has_belief",
            RobotFlag::HasBallBelief => "has_ball_belief",
            RobotFlag::HoldsBall => "holds_ball",
            RobotFlag::Supports => "supports",
        }
    }
}

/// The page's tracks: the bytes, and the role names their role channel indexes.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracks {
    /// The layout above.
    pub bytes: Vec<u8>,
    /// Every role name the frames use, in the order they first appear.
    pub roles: Vec<String>,
}

/// A length in millimetres, clamped to i16.
fn millimetres(metres: f64) -> i16 {
    clamped(metres * 1e3)
}

/// An angle or correlation in steps of 1e-4, clamped to i16.
fn ten_thousandths(value: f64) -> i16 {
    clamped(value * 1e4)
}

fn clamped(value: f64) -> i16 {
    value.round().clamp(i16::MIN as f64, i16::MAX as f64) as i16
}

/// Deviations and correlation of a covariance `[xx, xy, yy]`: mm, mm, 1e-4.
fn deviations(covariance: [f64; 3], scale: f64) -> [i16; 3] {
    let [xx, xy, yy] = covariance.map(|value| if value.is_finite() { value } else { 0.0 });
    let (deviation_x, deviation_y) = (xx.max(0.0).sqrt(), yy.max(0.0).sqrt());
    let correlation =
        if deviation_x * deviation_y > 0.0 { (xy / (deviation_x * deviation_y)).clamp(-1.0, 1.0) } else { 0.0 };
    [clamped(deviation_x * scale), clamped(deviation_y * scale), ten_thousandths(correlation)]
}

/// The channels of `robot`; `holds` when it holds the ball; `role` its role's index; `field` the
/// number of its plan's sampled field.
fn robot_channels(robot: &RobotFrame, holds: bool, role: usize, field: u16) -> [i16; ROBOT_CHANNELS] {
    let mut channels = [0; ROBOT_CHANNELS];
    let mut set = |channel: RobotChannel, value: i16| channels[channel as usize] = value;
    let truth = &robot.truth;
    set(RobotChannel::X, millimetres(truth.x));
    set(RobotChannel::Y, millimetres(truth.y));
    set(RobotChannel::Theta, ten_thousandths(truth.theta));
    set(RobotChannel::HeadPan, ten_thousandths(robot.posture.head_pan));
    let mut flags = 0;
    if let Some(belief) = &robot.belief {
        let [x, y, theta] = belief.pose;
        let [deviation_x, deviation_y, correlation] = deviations(belief.position_covariance, 1e3);
        set(RobotChannel::BeliefX, millimetres(x));
        set(RobotChannel::BeliefY, millimetres(y));
        set(RobotChannel::BeliefTheta, ten_thousandths(theta));
        set(RobotChannel::BeliefDeviationX, deviation_x);
        set(RobotChannel::BeliefDeviationY, deviation_y);
        set(RobotChannel::BeliefCorrelation, correlation);
        set(RobotChannel::BeliefDeviationTheta, ten_thousandths(belief.heading_variance.max(0.0).sqrt()));
        flags |= RobotFlag::HasBelief as i16;
    }
    if let Some(ball) = &robot.ball_belief {
        let [deviation_x, deviation_y, correlation] = deviations(ball.covariance, 1e3);
        set(RobotChannel::BallX, millimetres(ball.position[0]));
        set(RobotChannel::BallY, millimetres(ball.position[1]));
        set(RobotChannel::BallDeviationX, deviation_x);
        set(RobotChannel::BallDeviationY, deviation_y);
        set(RobotChannel::BallCorrelation, correlation);
        flags |= RobotFlag::HasBallBelief as i16;
    }
    set(RobotChannel::SupportField, field as i16);
    if let Some(support) = &robot.support {
        set(RobotChannel::SupportTargetX, millimetres(support.target[0]));
        set(RobotChannel::SupportTargetY, millimetres(support.target[1]));
        flags |= RobotFlag::Supports as i16;
    }
    for (flag, on) in
        [(RobotFlag::Penalised, truth.penalised), (RobotFlag::SeesBall, robot.sees_ball), (RobotFlag::HoldsBall, holds)]
    {
        if on {
            flags |= flag as i16;
        }
    }
    set(RobotChannel::Role, role as i16);
    set(RobotChannel::Flags, flags);
    channels
}

/// Checks that `frame` holds the robots `players` in their order, and that it comes after the
/// frame at `previous_t` seconds: the page reads the tracks by those two facts.
fn check_frame(frame: &MatchFrame, players: &[PlayerId], previous_t: Option<f64>) -> Result<(), ViewError> {
    let robots: Vec<PlayerId> =
        frame.robots.iter().map(|robot| PlayerId { team: robot.truth.team, player: robot.truth.player }).collect();
    if robots != players {
        return Err(ViewError::FrameRobots { t: frame.t, found: robots.len(), expected: players.len() });
    }
    if !frame.t.is_finite() || previous_t.is_some_and(|previous| frame.t <= previous) {
        return Err(ViewError::FrameOrder { t: frame.t });
    }
    Ok(())
}

/// The tracks of `frames`, whose robots are `players` in order, each following the sampled field
/// `grid_of[frame * players + robot]` ([`crate::NO_FIELD`] for none); a frame with other robots,
/// or out of time order, is an error.
pub fn encode_tracks(frames: &[MatchFrame], players: &[PlayerId], grid_of: &[u16]) -> Result<Tracks, ViewError> {
    let robots = players.len();
    let mut roles: Vec<String> = Vec::new();
    let mut times = Vec::with_capacity(frames.len() * 4);
    let mut ball = Vec::with_capacity(frames.len() * 4);
    let mut channels = Vec::with_capacity(frames.len() * robots * ROBOT_CHANNELS * 2);
    let mut previous_t = None;
    for (frame_index, frame) in frames.iter().enumerate() {
        check_frame(frame, players, previous_t)?;
        previous_t = Some(frame.t);
        let milliseconds = (frame.t * 1e3).round().clamp(0.0, i32::MAX as f64) as i32;
        times.extend_from_slice(&milliseconds.to_le_bytes());
        for coordinate in frame.ball {
            ball.extend_from_slice(&millimetres(coordinate).to_le_bytes());
        }
        for (index, (robot, id)) in frame.robots.iter().zip(players).enumerate() {
            let role = match roles.iter().position(|known| *known == robot.role) {
                Some(index) => index,
                None => {
                    roles.push(robot.role.clone());
                    roles.len() - 1
                }
            };
            let holds = frame.ball_held_by == Some(*id);
            let field = grid_of.get(frame_index * robots + index).copied().unwrap_or(crate::NO_FIELD);
            for value in robot_channels(robot, holds, role, field) {
                channels.extend_from_slice(&value.to_le_bytes());
            }
        }
    }
    let mut bytes = times;
    bytes.append(&mut ball);
    bytes.append(&mut channels);
    Ok(Tracks { bytes, roles })
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_sim::referee::TeamSide;
    use cmpack_sim::simulated_match::{BallBelief, PoseBelief, PostureFrame, RobotTruth};

    fn robot(player: u8, role: &str, belief: bool) -> RobotFrame {
        RobotFrame {
            truth: RobotTruth { team: TeamSide::Home, player, x: 1.2345, y: -40.0, theta: -3.1, penalised: true },
            posture: PostureFrame {
                body_height: 0.1,
                body_pitch: 0.0,
                head_tilt: 0.0,
                head_pan: -0.75,
                head_roll: 0.0,
            },
            belief: belief.then_some(PoseBelief {
                pose: [1.0, 0.5, 0.25],
                position_covariance: [0.04, -0.005, 0.01],
                heading_variance: 0.0009,
            }),
            ball_belief: belief.then_some(BallBelief { position: [-0.5, 0.75], covariance: [1e-4, 0.0, 4e-4] }),
            sees_ball: belief,
            role: role.to_owned(),
            support: None,
            radial: None,
        }
    }

    fn i16_at(bytes: &[u8], index: usize) -> i16 {
        i16::from_le_bytes([bytes[2 * index], bytes[2 * index + 1]])
    }

    #[test]
    fn frames_are_quantised_in_the_documented_layout() {
        let players = [PlayerId { team: TeamSide::Home, player: 1 }, PlayerId { team: TeamSide::Home, player: 2 }];
        let frame = |t: f64, role: &str| MatchFrame {
            t,
            ball: [2.0, -0.0016],
            ball_held_by: Some(players[1]),
            robots: vec![robot(1, "goalie", false), robot(2, role, true)],
        };
        let fields = [crate::NO_FIELD, crate::NO_FIELD, crate::NO_FIELD, 7];
        let mut frames = [frame(0.04, "chasing"), frame(0.08, "goalie")];
        frames[1].robots[1].support = Some(cmpack_sim::simulated_match::SupportRecord {
            role: "offensive".to_owned(),
            ball: [0.0, 0.0],
            attacker: None,
            teammates: Vec::new(),
            target: [0.5, -1.25],
        });
        let tracks = encode_tracks(&frames, &players, &fields).unwrap();
        assert_eq!(tracks.roles, ["goalie", "chasing"]);
        let bytes = &tracks.bytes;
        assert_eq!(bytes.len(), 2 * 4 + 2 * 4 + 2 * 2 * ROBOT_CHANNELS * 2);
        assert_eq!(i32::from_le_bytes(bytes[4..8].try_into().unwrap()), 80);
        let robots = &bytes[16..];
        assert_eq!(i16_at(&bytes[8..], 0), 2000);
        assert_eq!(i16_at(&bytes[8..], 1), -2, "to the nearest millimetre");
        let channel = |frame: usize, robot: usize, channel: RobotChannel| {
            i16_at(robots, (frame * 2 + robot) * ROBOT_CHANNELS + channel as usize)
        };
        assert_eq!(channel(0, 0, RobotChannel::X), 1235);
        assert_eq!(channel(0, 0, RobotChannel::Y), i16::MIN, "clamped");
        assert_eq!(channel(0, 0, RobotChannel::Theta), -31000);
        assert_eq!(channel(0, 0, RobotChannel::Flags), RobotFlag::Penalised as i16);
        assert_eq!(channel(0, 0, RobotChannel::BeliefX), 0);
        assert_eq!(channel(0, 1, RobotChannel::BeliefDeviationX), 200);
        assert_eq!(channel(0, 1, RobotChannel::BeliefDeviationY), 100);
        assert_eq!(channel(0, 1, RobotChannel::BeliefCorrelation), -2500);
        assert_eq!(channel(0, 1, RobotChannel::BeliefDeviationTheta), 300);
        assert_eq!(channel(0, 1, RobotChannel::BallY), 750);
        assert_eq!(channel(0, 1, RobotChannel::BallDeviationY), 20);
        assert_eq!(channel(0, 1, RobotChannel::HeadPan), -7500);
        assert_eq!(channel(0, 1, RobotChannel::Role), 1);
        assert_eq!(channel(1, 1, RobotChannel::Role), 0);
        assert_eq!(channel(0, 1, RobotChannel::Flags), 1 | 2 | 4 | 8 | 16);
        assert_eq!(channel(0, 1, RobotChannel::SupportField), -1, "none, as u16 bits");
        assert_eq!(channel(1, 1, RobotChannel::SupportField), 7);
        assert_eq!(
            (channel(1, 1, RobotChannel::SupportTargetX), channel(1, 1, RobotChannel::SupportTargetY)),
            (500, -1250)
        );
        assert_eq!(channel(1, 1, RobotChannel::Flags) & RobotFlag::Supports as i16, 32);
        assert!(RobotChannel::ALL.iter().enumerate().all(|(index, channel)| *channel as usize == index));
        assert_eq!(RobotFlag::ALL.iter().map(|flag| *flag as i16).sum::<i16>(), 63, "one bit each");
    }

    #[test]
    fn frames_with_other_robots_or_out_of_order_are_refused() {
        let players = [PlayerId { team: TeamSide::Home, player: 1 }, PlayerId { team: TeamSide::Home, player: 2 }];
        let frame = |t: f64, robots: Vec<RobotFrame>| MatchFrame { t, ball: [0.0, 0.0], ball_held_by: None, robots };
        let both = || vec![robot(1, "goalie", false), robot(2, "chasing", false)];
        let swapped = vec![robot(2, "chasing", false), robot(1, "goalie", false)];
        for robots in [vec![robot(1, "goalie", false)], swapped] {
            let refused = encode_tracks(&[frame(0.04, both()), frame(0.08, robots)], &players, &[]);
            assert!(matches!(refused, Err(ViewError::FrameRobots { t: 0.08, expected: 2, .. })), "{refused:?}");
        }
        let backwards = encode_tracks(&[frame(0.08, both()), frame(0.04, both())], &players, &[]);
        assert!(matches!(backwards, Err(ViewError::FrameOrder { t: 0.04 })), "{backwards:?}");
    }
}
