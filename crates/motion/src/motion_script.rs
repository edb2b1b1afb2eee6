//! Keyframe motion scripts (kicks, the trap, get-up) in text files: a line per keyframe with its
//! time and the 15 joint angles (12 leg joints, then head tilt, pan and roll), and at most one
//! `strike` line (a kick's contact) and one `catch` line (a trap's); between keyframes every joint
//! eases from rest to rest, so a script never jumps.

use std::path::{Path, PathBuf};

use cmpack_aibo::{Ers210Body, JointLimit, Leg, LegJoint};
use cmpack_config::TomlFileError;

use crate::catch::Catch;
use crate::hermite::smooth_step;
use crate::leg_angles::{BodyLegAngles, LegAngles};
use crate::motion_frame::HeadAngles;
use crate::strike::Strike;

/// Numbers on a keyframe line: the time, 12 leg joints, 3 head joints.
const NUMBERS_PER_LINE: usize = 16;
/// The head columns' names, after the leg columns.
const HEAD_COLUMNS: [&str; 3] = ["head_tilt", "head_pan", "head_roll"];

/// One keyframe: every joint's angle at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Keyframe {
    /// Seconds from the script's start.
    pub time: f64,
    /// The leg joints, ordered like `Leg::ALL`.
    pub leg_angles: BodyLegAngles,
    /// The head joints.
    pub head: HeadAngles,
}

/// A parsed, checked script: at least one keyframe, the first at time 0, times increasing, every
/// angle within its joint's limits.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionScript {
    name: String,
    keyframes: Vec<Keyframe>,
    strike: Option<Strike>,
    catch: Option<Catch>,
}

/// The scripts shipped in `crates/motion/scripts/`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BuiltinScript {
    /// Both front legs strike forward.
    ForwardKick,
    /// The left front leg pushes the ball to the left.
    SideKickLeft,
    /// The right front leg pushes the ball to the right.
    SideKickRight,
    /// The head sweeps across the ball.
    HeadKick,
    /// The head comes down onto a ball between the front legs and holds it under the chin.
    Trap,
    /// Rolls upright from lying on the right side.
    GetUp,
}

impl BuiltinScript {
    /// Every shipped script.
    pub const ALL: [BuiltinScript; 6] = [
        BuiltinScript::ForwardKick,
        BuiltinScript::SideKickLeft,
        BuiltinScript::SideKickRight,
        BuiltinScript::HeadKick,
        BuiltinScript::Trap,
        BuiltinScript::GetUp,
    ];

    /// The script's name (its file is `scripts/<name>.txt`).
    pub fn name(self) -> &'static str {
        match self {
            BuiltinScript::ForwardKick => "forward_kick",
            BuiltinScript::SideKickLeft => "side_kick_left",
            BuiltinScript::SideKickRight => "side_kick_right",
            BuiltinScript::HeadKick => "head_kick",
            BuiltinScript::Trap => "trap",
            BuiltinScript::GetUp => "get_up",
        }
    }

    /// The script named `name`, if shipped.
    pub fn from_name(name: &str) -> Option<BuiltinScript> {
        BuiltinScript::ALL.into_iter().find(|script| script.name() == name)
    }

    fn file_text(self) -> &'static str {
        match self {
            BuiltinScript::ForwardKick => include_str!("../scripts/forward_kick.txt"),
            BuiltinScript::SideKickLeft => include_str!("../scripts/side_kick_left.txt"),
            BuiltinScript::SideKickRight => include_str!("../scripts/side_kick_right.txt"),
            BuiltinScript::HeadKick => include_str!("../scripts/head_kick.txt"),
            BuiltinScript::Trap => include_str!("../scripts/trap.txt"),
            BuiltinScript::GetUp => include_str!("../scripts/get_up.txt"),
        }
    }
}

impl MotionScript {
    /// A shipped script, checked against the default ERS-210 limits (this crate's tests load each).
    pub fn builtin(script: BuiltinScript) -> MotionScript {
        let path = format!("scripts/{}.txt", script.name());
        match MotionScript::parse(script.file_text(), Path::new(&path), &Ers210Body::default()) {
            Ok(parsed) => parsed,
            Err(error) => unreachable!("the shipped script is tested to load: {error}"),
        }
    }

    /// Reads a script file; its name is the file's stem.
    pub fn from_file(path: &Path, body: &Ers210Body) -> Result<MotionScript, TomlFileError> {
        let text =
            std::fs::read_to_string(path).map_err(|source| TomlFileError::Read { path: path.to_owned(), source })?;
        MotionScript::parse(&text, path, body)
    }

    /// Parses script `text` read from `path` (named in errors, with the line and the column at fault).
    pub fn parse(text: &str, path: &Path, body: &Ers210Body) -> Result<MotionScript, TomlFileError> {
        let invalid = |line: usize, field: &str, message: String| TomlFileError::Invalid {
            path: PathBuf::from(path),
            line: Some(line),
            field: field.to_owned(),
            message,
        };
        let columns = column_names();
        let limits = column_limits(body);
        let mut keyframes: Vec<Keyframe> = Vec::new();
        let mut strike: Option<(usize, Strike)> = None;
        let mut catch: Option<(usize, Catch)> = None;
        for (index, line) in text.lines().enumerate() {
            let number = index + 1;
            let content = line.split('#').next().unwrap_or("").trim();
            if content.is_empty() {
                continue;
            }
            let words: Vec<&str> = content.split_whitespace().collect();
            if words[0] == "strike" || words[0] == "catch" {
                let directive = words[0];
                let once = |taken: bool| match taken {
                    true => Err(invalid(number, directive, format!("a script has one {directive} line"))),
                    false => Ok(number),
                };
                let bad = |message| invalid(number, directive, message);
                if directive == "strike" {
                    strike = Some((once(strike.is_some())?, Strike::parse(&words[1..]).map_err(bad)?));
                } else {
                    catch = Some((once(catch.is_some())?, Catch::parse(&words[1..]).map_err(bad)?));
                }
                continue;
            }
            if words.len() != NUMBERS_PER_LINE {
                return Err(invalid(
                    number,
                    "keyframe",
                    format!("expected {NUMBERS_PER_LINE} numbers (time and 15 angles), found {}", words.len()),
                ));
            }
            let mut values = [0.0; NUMBERS_PER_LINE];
            for (column, word) in words.iter().enumerate() {
                let value: f64 = word
                    .parse()
                    .ok()
                    .filter(|value: &f64| value.is_finite())
                    .ok_or_else(|| invalid(number, &columns[column], format!("`{word}` is not a finite number")))?;
                if let Some(limit) = limits[column]
                    && !limit.contains(value)
                {
                    return Err(invalid(
                        number,
                        &columns[column],
                        format!("{value} rad is outside the joint's limits [{:.4}, {:.4}] rad", limit.min, limit.max),
                    ));
                }
                values[column] = value;
            }
            let time = values[0];
            match keyframes.last() {
                None if time != 0.0 => {
                    return Err(invalid(number, "time", "the first keyframe must be at time 0".into()));
                }
                Some(previous) if time <= previous.time => {
                    return Err(invalid(number, "time", format!("{time} s does not come after {} s", previous.time)));
                }
                _ => {}
            }
            keyframes.push(Keyframe {
                time,
                leg_angles: std::array::from_fn(|leg| {
                    LegAngles::from_array(std::array::from_fn(|joint| values[1 + 3 * leg + joint]))
                }),
                head: HeadAngles { tilt: values[13], pan: values[14], roll: values[15] },
            });
        }
        if keyframes.is_empty() {
            return Err(invalid(1, "keyframe", "the script has no keyframes".into()));
        }
        let duration = keyframes.last().map_or(0.0, |last| last.time);
        let moments = [
            ("strike", strike.as_ref().map(|(line, strike)| (*line, strike.time))),
            ("catch", catch.map(|(line, catch)| (line, catch.time))),
        ];
        for (directive, moment) in moments {
            if let Some((line, time)) = moment
                && time > duration
            {
                return Err(invalid(line, directive, format!("{time} s is after the script's end at {duration} s")));
            }
        }
        let name = path.file_stem().map_or_else(|| "script".to_owned(), |stem| stem.to_string_lossy().into_owned());
        Ok(MotionScript {
            name,
            keyframes,
            strike: strike.map(|(_, strike)| strike),
            catch: catch.map(|(_, catch)| catch),
        })
    }

    /// The script's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// When and how the script strikes the ball, if it is a kick.
    pub fn strike(&self) -> Option<&Strike> {
        self.strike.as_ref()
    }

    /// When the script's trap closes on the ball, if it is a trap.
    pub fn catch(&self) -> Option<Catch> {
        self.catch
    }

    /// The keyframes, in time order.
    pub fn keyframes(&self) -> &[Keyframe] {
        &self.keyframes
    }

    /// Time of the last keyframe, seconds.
    pub fn duration(&self) -> f64 {
        self.keyframes.last().map_or(0.0, |last| last.time)
    }

    /// Every joint at `time` seconds from the start (held at the ends).
    pub fn sample(&self, time: f64) -> Keyframe {
        let after = self.keyframes.partition_point(|keyframe| keyframe.time <= time);
        if after == 0 || after == self.keyframes.len() {
            let held = if after == 0 { self.keyframes[0] } else { self.keyframes[after - 1] };
            return Keyframe { time, ..held };
        }
        let (from, to) = (&self.keyframes[after - 1], &self.keyframes[after]);
        let ease = smooth_step((time - from.time) / (to.time - from.time));
        Keyframe {
            time,
            leg_angles: std::array::from_fn(|leg| from.leg_angles[leg].lerp(to.leg_angles[leg], ease)),
            head: from.head.lerp(to.head, ease),
        }
    }
}

/// `time`, then `lf_rotator` ... `rh_knee`, then the head columns.
fn column_names() -> Vec<String> {
    let mut names = vec!["time".to_owned()];
    for leg in Leg::ALL {
        names.extend(LegJoint::ALL.map(|joint| format!("{}_{}", leg.name(), joint.name())));
    }
    names.extend(HEAD_COLUMNS.map(str::to_owned));
    names
}

/// Each column's joint limit (none for the time).
fn column_limits(body: &Ers210Body) -> [Option<JointLimit>; NUMBERS_PER_LINE] {
    let legs = &body.legs;
    let leg_limits = [legs.rotator, legs.shoulder, legs.knee];
    let head = [body.head.tilt, body.head.pan, body.head.roll];
    std::array::from_fn(|column| match column {
        0 => None,
        1..=12 => Some(leg_limits[(column - 1) % 3]),
        _ => Some(head[column - 13]),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shipped_script_loads_and_ends_where_it_starts() {
        for script in BuiltinScript::ALL {
            let parsed = MotionScript::builtin(script);
            assert_eq!(parsed.name(), script.name());
            assert!(parsed.duration() > 0.0);
            let (first, last) = (parsed.keyframes()[0], *parsed.keyframes().last().unwrap());
            assert_eq!(first.leg_angles, last.leg_angles, "{script:?} ends in the pose it starts from");
        }
    }

    #[test]
    fn the_kicks_strike_during_their_swing_the_trap_catches_and_the_get_up_does_neither() {
        for script in BuiltinScript::ALL {
            let parsed = MotionScript::builtin(script);
            match (script, parsed.strike(), parsed.catch()) {
                (BuiltinScript::GetUp, None, None) => {}
                (BuiltinScript::Trap, None, Some(catch)) => {
                    assert!(catch.time > 0.0 && catch.time < parsed.duration());
                    assert!(parsed.sample(catch.time).head.tilt < -1.0, "the head is down when the trap closes");
                    let last = parsed.keyframes().last().unwrap();
                    assert!(last.head.tilt < -1.0, "the trap ends with the head down on the ball");
                }
                (BuiltinScript::GetUp | BuiltinScript::Trap, strike, catch) => {
                    panic!("{}: strike {strike:?}, catch {catch:?}", script.name())
                }
                (_, None, _) => panic!("{} has no strike", script.name()),
                (_, Some(strike), catch) => {
                    assert!(strike.time > 0.0 && strike.time < parsed.duration() && strike.speed > 0.0);
                    assert_eq!(catch, None, "{} kicks and does not catch", script.name());
                }
            }
        }
        let forward = MotionScript::builtin(BuiltinScript::ForwardKick);
        assert_eq!(forward.strike().unwrap().direction, 0.0);
        let left = MotionScript::builtin(BuiltinScript::SideKickLeft);
        assert!(left.strike().unwrap().direction > 1.5);
        let body = Ers210Body::default();
        let still = "0 -0.485 0.146 0.650 -0.485 0.146 0.650 -0.839 0.191 1.744 -0.839 0.191 1.744 0 0 0\n";
        for (directive, line, complaint) in [
            ("strike 2.0 lf 0 1\n", "k.txt:2: strike:", "after the script's end"),
            ("strike 0 lf 0 1\nstrike 0 rf 0 1\n", "k.txt:3", "one strike"),
            ("catch 1.5\n", "k.txt:2: catch:", "after the script's end"),
            ("catch 0\ncatch 0\n", "k.txt:3", "one catch"),
        ] {
            let text = format!("{still}{directive}");
            let error = MotionScript::parse(&text, Path::new("k.txt"), &body).unwrap_err().to_string();
            assert!(error.contains(line) && error.contains(complaint), "{directive:?}: {error}");
        }
    }

    #[test]
    fn sampling_eases_between_keyframes_and_holds_at_the_ends() {
        let script = MotionScript::builtin(BuiltinScript::ForwardKick);
        let [first, second] = [script.keyframes()[0], script.keyframes()[1]];
        let halfway = script.sample((first.time + second.time) / 2.0);
        let expected = (first.leg_angles[0].knee + second.leg_angles[0].knee) / 2.0;
        assert!((halfway.leg_angles[0].knee - expected).abs() < 1e-12);
        assert_eq!(script.sample(-1.0).leg_angles, first.leg_angles);
        assert_eq!(script.sample(100.0).leg_angles, script.keyframes().last().unwrap().leg_angles);
    }

    #[test]
    fn bad_lines_name_file_line_and_column() {
        let body = Ers210Body::default();
        let good = "0.0 0 0 0  0 0 0  0 0 0  0 0 0  0 0 0\n";
        let error = |text: &str| MotionScript::parse(text, Path::new("kick.txt"), &body).unwrap_err().to_string();
        assert_eq!(
            error(&format!("{good}0.5 0 0 3.0  0 0 0  0 0 0  0 0 0  0 0 0\n")),
            "kick.txt:2: lf_knee: 3 rad is outside the joint's limits [-0.4712, 2.5656] rad"
        );
        assert!(
            error(&format!("# c\n{good}0.5 0 0 x 0 0 0 0 0 0 0 0 0 0 0 0\n")).starts_with("kick.txt:3: lf_knee: `x`")
        );
        assert!(error(&format!("{good}{good}")).starts_with("kick.txt:2: time:"));
        assert!(error("0.0 1 2\n").starts_with("kick.txt:1: keyframe: expected 16 numbers"));
        assert!(error("# nothing\n").contains("no keyframes"));
    }
}
