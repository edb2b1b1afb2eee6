//! A replay for other tools (pandas, a notebook): one JSON line a frame with the truth,
//! `{"t", "ball": [x, y], "robots": [{"team", "player", "x", "y", "theta", "penalised"}...]}`, and
//! one line per referee event, `{"t", "event", "team", "player"}`, in the order of match time
//! (home field frame, metres, radians).

use std::io::Write;

use serde::Serialize;

use crate::referee::{RefereeEvent, TeamSide};
use crate::replay::file::write_line;
use crate::replay::{Replay, ReplayError};
use crate::simulated_match::{MatchFrame, RobotTruth};

/// One exported frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExportFrame {
    /// Match time, seconds.
    pub t: f64,
    /// The ball.
    pub ball: [f64; 2],
    /// The robots.
    pub robots: Vec<RobotTruth>,
}

impl From<&MatchFrame> for ExportFrame {
    fn from(frame: &MatchFrame) -> Self {
        Self { t: frame.t, ball: frame.ball, robots: frame.robots.iter().map(|robot| robot.truth).collect() }
    }
}

/// One exported referee event.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExportEvent {
    /// Match time, seconds.
    pub t: f64,
    /// What happened: `goal`, `penalty`, `kick_off` ...
    pub event: &'static str,
    /// The team it concerns, if one.
    pub team: Option<TeamSide>,
    /// The player it concerns, if one.
    pub player: Option<u8>,
}

impl From<&RefereeEvent> for ExportEvent {
    fn from(event: &RefereeEvent) -> Self {
        Self { t: event.t, event: event.kind.name(), team: event.team, player: event.player }
    }
}

/// Writes `replay`'s frames and events as JSON lines to `out`; the number of lines written.
pub fn export_frames(replay: &Replay, out: &mut impl Write) -> Result<usize, ReplayError> {
    let mut written = 0;
    let mut events = replay.record.events.iter().peekable();
    for frame in &replay.record.frames {
        while let Some(event) = events.next_if(|event| event.t <= frame.t) {
            write_line(out, &ExportEvent::from(event))?;
            written += 1;
        }
        write_line(out, &ExportFrame::from(frame))?;
        written += 1;
    }
    for event in events {
        write_line(out, &ExportEvent::from(event))?;
        written += 1;
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::referee::EventKind;
    use crate::replay::ReplayHeader;
    use crate::simulated_match::{MatchRecord, PlayerId, PostureFrame, RobotFrame};

    #[test]
    fn frames_and_events_are_lines_in_the_order_of_match_time() {
        let id = PlayerId { team: TeamSide::Home, player: 2 };
        let robot = RobotFrame {
            truth: RobotTruth { team: TeamSide::Home, player: 2, x: 1.5, y: -0.5, theta: 0.25, penalised: true },
            posture: PostureFrame { body_height: 0.1, body_pitch: 0.0, head_tilt: 0.0, head_pan: 0.0, head_roll: 0.0 },
            belief: None,
            ball_belief: None,
            sees_ball: false,
            role: "penalised".to_owned(),
            support: None,
            radial: None,
        };
        let frame = |t| MatchFrame { t, ball: [0.25, 0.5], ball_held_by: None, robots: vec![robot.clone()] };
        let penalty = RefereeEvent {
            t: 0.05,
            kind: EventKind::Penalty { reason: crate::referee::PenaltyReason::BallHolding },
            team: Some(TeamSide::Home),
            player: Some(2),
        };
        let record = MatchRecord {
            frames: vec![frame(0.04), frame(0.08)],
            messages: Vec::new(),
            events: vec![penalty],
            camera: Vec::new(),
        };
        let header = ReplayHeader::current("chasers", "chasers", 1, "modelled", 1.0, vec![id]);
        let replay = Replay { header, record, players: Vec::new() };
        let mut out = Vec::new();
        assert_eq!(export_frames(&replay, &mut out).unwrap(), 3);
        let text = String::from_utf8(out).unwrap();
        let frame_line = r#"{"t":0.04,"ball":[0.25,0.5],"robots":[{"team":"home","player":2,"x":1.5,"y":-0.5,"theta":0.25,"penalised":true}]}"#;
        let event_line = r#"{"t":0.05,"event":"penalty","team":"home","player":2}"#;
        let expected = format!("{frame_line}\n{event_line}\n{}\n", frame_line.replace("0.04", "0.08"));
        assert_eq!(text, expected);
    }
}
