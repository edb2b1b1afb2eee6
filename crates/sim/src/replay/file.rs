//! Writing a match's record as a replay, and reading one back: the header line, then the frames,
//! the messages and the referee's events as tagged lines in the order of match time, then each
//! robot's numbers.

use std::io::{BufRead, BufReader, BufWriter, Read, Write};

use flate2::Compression;
use flate2::read::GzDecoder;
use flate2::write::GzEncoder;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::referee::RefereeEvent;
use crate::replay::{REPLAY_FORMAT, REPLAY_VERSION, ReplayHeader};
use crate::simulated_match::{CameraFrame, MatchFrame, MatchRecord, PlayerStats, SentMessage};

/// A replay: what match it was, its record, and each robot's numbers at the end.
#[derive(Debug, Clone, PartialEq)]
pub struct Replay {
    /// The header.
    pub header: ReplayHeader,
    /// The frames, messages and events.
    pub record: MatchRecord,
    /// Each robot's numbers at the end of the match.
    pub players: Vec<PlayerStats>,
}

/// Why a replay could not be read.
#[derive(Debug, Error)]
pub enum ReplayError {
    /// Reading or writing failed.
    #[error("{0}")]
    Io(#[from] std::io::Error),
    /// The file is not a gzip stream of JSON lines.
    #[error("not a cmpack replay (expected a gzip-compressed stream of JSON lines): {0}")]
    NotCompressed(std::io::Error),
    /// The file has no header line.
    #[error("empty: expected a header line first")]
    Empty,
    /// The header names another format.
    #[error("line 1: format is {found:?}, expected {REPLAY_FORMAT:?}")]
    Format {
        /// What the header says.
        found: String,
    },
    /// The header names another version.
    #[error("line 1: replay version {found}, but this cmpack reads version {REPLAY_VERSION} only")]
    Version {
        /// What the header says.
        found: u32,
    },
    /// A line is not what the layout says.
    #[error("line {line}: {message}")]
    Line {
        /// Its number, from 1.
        line: usize,
        /// What is wrong with it.
        message: String,
    },
}

/// One line after the header: a frame, a message or an event (owned when read, borrowed when written).
#[derive(Debug, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
enum ReplayLine<Frame, Message, Event, Camera, Players> {
    Frame(Frame),
    Message(Message),
    Event(Event),
    Camera(Camera),
    Players(Players),
}

/// What a header must have for the rest of it to be read: its format and version.
#[derive(Debug, Deserialize)]
struct HeaderStart {
    format: String,
    version: u32,
}

/// Writes `value` as one JSON line.
pub(crate) fn write_line(out: &mut impl Write, value: &impl Serialize) -> Result<(), ReplayError> {
    serde_json::to_writer(&mut *out, value).map_err(std::io::Error::from)?;
    out.write_all(b"\n")?;
    Ok(())
}

/// Writes `replay` to `writer`: the same replay gives the same bytes.
pub fn write_replay(writer: impl Write, replay: &Replay) -> Result<(), ReplayError> {
    type Borrowed<'a> =
        ReplayLine<&'a MatchFrame, &'a SentMessage, &'a RefereeEvent, &'a CameraFrame, &'a [PlayerStats]>;
    let (header, record) = (&replay.header, &replay.record);
    // serde_json writes a value in many small pieces: buffer them before the compressor sees them.
    let mut out = BufWriter::new(GzEncoder::new(writer, Compression::default()));
    write_line(&mut out, header)?;
    let (mut messages, mut events) = (record.messages.iter().peekable(), record.events.iter().peekable());
    // The events and messages up to `until`, the earlier first (an event before a message at the same time).
    let mut write_until = |out: &mut BufWriter<GzEncoder<_>>, until: f64| -> Result<(), ReplayError> {
        loop {
            let event_at = events.peek().map(|event| event.t).filter(|&t| t <= until);
            let message_at = messages.peek().map(|message| message.t).filter(|&t| t <= until);
            let event_first = match (event_at, message_at) {
                (None, None) => return Ok(()),
                (Some(event_at), Some(message_at)) => event_at <= message_at,
                (event_at, _) => event_at.is_some(),
            };
            if event_first {
                write_line(out, &Borrowed::Event(events.next().expect("peeked")))?;
            } else {
                write_line(out, &Borrowed::Message(messages.next().expect("peeked")))?;
            }
        }
    };
    let mut camera = record.camera.iter().peekable();
    for frame in &record.frames {
        write_until(&mut out, frame.t)?;
        write_line(&mut out, &Borrowed::Frame(frame))?;
        // A camera frame is taken with a recorded frame: it follows the frame of its time.
        while let Some(view) = camera.next_if(|view| view.t <= frame.t) {
            write_line(&mut out, &Borrowed::Camera(view))?;
        }
    }
    for view in camera {
        write_line(&mut out, &Borrowed::Camera(view))?;
    }
    write_until(&mut out, f64::INFINITY)?;
    write_line(&mut out, &Borrowed::Players(&replay.players))?;
    out.into_inner().map_err(|error| error.into_error())?.finish()?.flush()?;
    Ok(())
}

/// Reads a replay written by [`write_replay`] of this version.
pub fn read_replay(reader: impl Read) -> Result<Replay, ReplayError> {
    let mut lines = BufReader::new(GzDecoder::new(reader)).lines();
    let first = lines.next().ok_or(ReplayError::Empty)?.map_err(ReplayError::NotCompressed)?;
    let line_error = |line: usize, error: serde_json::Error| ReplayError::Line { line, message: error.to_string() };
    let start: HeaderStart = serde_json::from_str(&first).map_err(|error| line_error(1, error))?;
    if start.format != REPLAY_FORMAT {
        return Err(ReplayError::Format { found: start.format });
    }
    if start.version != REPLAY_VERSION {
        return Err(ReplayError::Version { found: start.version });
    }
    let header: ReplayHeader = serde_json::from_str(&first).map_err(|error| line_error(1, error))?;
    let (mut record, mut players) = (MatchRecord::default(), Vec::new());
    for (index, line) in lines.enumerate() {
        let number = index + 2;
        let line = line.map_err(|error| ReplayError::Line { line: number, message: error.to_string() })?;
        let parsed: ReplayLine<MatchFrame, SentMessage, RefereeEvent, CameraFrame, Vec<PlayerStats>> =
            serde_json::from_str(&line).map_err(|error| line_error(number, error))?;
        match parsed {
            ReplayLine::Frame(frame) if frame.robots.len() != header.players.len() => {
                return Err(ReplayError::Line {
                    line: number,
                    message: format!(
                        "the frame lists {} robots, the header {}",
                        frame.robots.len(),
                        header.players.len()
                    ),
                });
            }
            ReplayLine::Frame(frame) => record.frames.push(frame),
            ReplayLine::Message(message) => record.messages.push(message),
            ReplayLine::Event(event) => record.events.push(event),
            ReplayLine::Camera(view) => record.camera.push(view),
            ReplayLine::Players(stats) => players = stats,
        }
    }
    Ok(Replay { header, record, players })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::referee::{EventKind, TeamSide};
    use crate::simulated_match::{
        PerceptBox, PlayerId, PostureFrame, RadialRecord, RobotFrame, RobotTruth, SupportRecord,
    };

    fn robot(x: f64) -> RobotFrame {
        RobotFrame {
            truth: RobotTruth { team: TeamSide::Away, player: 3, x, y: -0.25, theta: 3.1, penalised: false },
            posture: PostureFrame {
                body_height: 0.11,
                body_pitch: 0.2,
                head_tilt: -0.3,
                head_pan: 0.4,
                head_roll: 0.0,
            },
            belief: None,
            ball_belief: None,
            sees_ball: true,
            role: "defensive supporter".to_owned(),
            support: (x < 0.06).then(|| SupportRecord {
                role: "defensive".to_owned(),
                ball: [0.5, -0.125],
                attacker: None,
                teammates: vec![[-2.0, 0.25]],
                target: [-1.0, 0.5],
            }),
            radial: (x < 0.06).then(|| RadialRecord {
                points_in_robot: [("wall".to_owned(), vec![[1.0, 0.25], [1.0, 0.3]])].into_iter().collect(),
            }),
        }
    }

    fn replay() -> Replay {
        let from = PlayerId { team: TeamSide::Away, player: 3 };
        let frame = |t: f64| MatchFrame { t, ball: [0.5, -0.125], ball_held_by: Some(from), robots: vec![robot(t)] };
        let event = |t: f64, kind| RefereeEvent { t, kind, team: Some(TeamSide::Home), player: None };
        let record = MatchRecord {
            frames: vec![frame(0.04), frame(0.08)],
            messages: vec![SentMessage { t: 0.05, from, pose: [1.0, 2.0, 0.5], ball: None, sees_ball: false }],
            events: vec![event(0.0, EventKind::KickOff), event(0.06, EventKind::Goal), event(0.1, EventKind::Finished)],
            camera: vec![CameraFrame {
                t: 0.08,
                player: from,
                width: 4,
                height: 2,
                class_runs: vec![(3, 5), (0, 3)],
                percepts: vec![PerceptBox { kind: "ball".to_owned(), label: "ball".to_owned(), bounds: [0, 0, 2, 1] }],
            }],
        };
        let header = ReplayHeader::current("chasers", "chasers", 9, "rendered", 10.0, vec![from]);
        Replay { header, record, players: Vec::new() }
    }

    fn written(replay: &Replay) -> Vec<u8> {
        let mut bytes = Vec::new();
        write_replay(&mut bytes, replay).unwrap();
        bytes
    }

    fn compressed(text: &str) -> Vec<u8> {
        let mut out = GzEncoder::new(Vec::new(), Compression::default());
        out.write_all(text.as_bytes()).unwrap();
        out.finish().unwrap()
    }

    #[test]
    fn a_replay_reads_back_as_it_was_written_in_the_order_of_match_time() {
        let replay = replay();
        let bytes = written(&replay);
        assert_eq!(read_replay(bytes.as_slice()).unwrap(), replay);
        assert_eq!(bytes, written(&replay), "the same replay, the same bytes");
        let mut text = String::new();
        GzDecoder::new(bytes.as_slice()).read_to_string(&mut text).unwrap();
        let kinds: Vec<&str> =
            text.lines().skip(1).map(|line| line.split('"').nth(1).expect("a tagged line")).collect();
        assert_eq!(kinds, ["event", "frame", "message", "event", "frame", "camera", "event", "players"]);
        assert!(text.starts_with(r#"{"format":"cmpack-replay","version":2,"#), "{text}");
        let frames: Vec<&str> = text.lines().filter(|line| line.starts_with(r#"{"frame""#)).collect();
        assert!(frames[0].contains(r#""radial":{"wall":[[1.0,0.25],[1.0,0.3]]}"#), "{}", frames[0]);
        assert!(!frames[1].contains(r#""radial""#) && !frames[1].contains(r#""support""#), "left out: {}", frames[1]);
    }

    #[test]
    fn another_version_another_format_or_a_bad_line_is_refused_with_its_reason() {
        let header = serde_json::to_string(&replay().header).unwrap();
        let past = header.replace(r#""version":2"#, r#""version":1"#);
        let error = read_replay(compressed(&past).as_slice()).unwrap_err();
        assert!(matches!(error, ReplayError::Version { found: 1 }), "{error}");
        assert!(error.to_string().contains("reads version 2 only"), "{error}");
        let other = header.replace("cmpack-replay", "movie");
        assert!(matches!(read_replay(compressed(&other).as_slice()), Err(ReplayError::Format { .. })));
        let bad = format!("{header}\n{{\"frame\": {{\"t\": 1.0}}}}\n");
        let error = read_replay(compressed(&bad).as_slice()).unwrap_err();
        assert!(error.to_string().starts_with("line 2: "), "{error}");
        let too_few = format!("{header}\n{}\n", r#"{"frame":{"t":1.0,"ball":[0,0],"ball_held_by":null,"robots":[]}}"#);
        let error = read_replay(compressed(&too_few).as_slice()).unwrap_err();
        assert_eq!(error.to_string(), "line 2: the frame lists 0 robots, the header 1");
        let error = read_replay(header.as_bytes()).unwrap_err();
        assert!(matches!(error, ReplayError::NotCompressed(_)), "{error}");
        assert!(matches!(read_replay(compressed("").as_slice()), Err(ReplayError::Empty)));
    }
}
