//! The robots' radial models as the page draws them, on the frames the record keeps them, each
//! binned as the model itself is, in [`RADIAL_BINS`] angle bins round the robot: little-endian
//! bytes, for each such frame its index (u32), then for each robot in the header's order, for
//! each kind of [`RADIAL_KINDS`] in turn, each bin's distance from the robot in steps of
//! [`RADIAL_STEP`] (u8: 0 for an empty bin, at least 1, at most 255 for anything farther). Empty
//! bins are most of them and a model changes little between frames: the bytes compress well (a
//! rendered match's models in a fifth of what points would take).

use std::f64::consts::TAU;

use cmpack_sim::simulated_match::MatchFrame;
use cmpack_vision::sonar::SonarObjectKind;

use crate::ViewError;

/// The kinds of object a radial model holds, in the order the page's bytes give them.
pub const RADIAL_KINDS: [SonarObjectKind; 8] = SonarObjectKind::ALL;
/// Angle bins in a full turn: 5 degrees each, the visual sonar's scan-line spacing; bin `b` is
/// centred `b` x 5 degrees left of straight ahead.
pub const RADIAL_BINS: usize = 72;
/// The distance step of the page's bins, metres.
pub const RADIAL_STEP: f64 = 0.02;

/// The bin and distance step of a point `(x, y)` of the robot frame.
fn binned(x: f64, y: f64) -> (usize, u8) {
    let bin = ((y.atan2(x) / (TAU / RADIAL_BINS as f64)).round() as i64).rem_euclid(RADIAL_BINS as i64) as usize;
    let steps = (x.hypot(y) / RADIAL_STEP).round().clamp(1.0, 255.0) as u8;
    (bin, steps)
}

/// The radial bins of `frames`, each with `robots` robots (the tracks have checked that).
pub fn encode_radial_points(frames: &[MatchFrame], robots: usize) -> Result<Vec<u8>, ViewError> {
    let mut bytes = Vec::new();
    let per_robot = RADIAL_KINDS.len() * RADIAL_BINS;
    for (index, frame) in frames.iter().enumerate() {
        if frame.robots.iter().all(|robot| robot.radial.is_none()) {
            continue;
        }
        let index =
            u32::try_from(index).map_err(|_| ViewError::Replay("more frames than the page can index".into()))?;
        bytes.extend_from_slice(&index.to_le_bytes());
        for robot in frame.robots.iter().take(robots) {
            let start = bytes.len();
            bytes.resize(start + per_robot, 0);
            for (name, points) in robot.radial.iter().flat_map(|radial| &radial.points_in_robot) {
                let kind = RADIAL_KINDS.iter().position(|kind| kind.name() == name).ok_or_else(|| {
                    ViewError::Replay(format!(
                        "the radial model at {} s holds points of the unknown kind {name:?}",
                        frame.t
                    ))
                })?;
                for &[x, y] in points {
                    let (bin, steps) = binned(x, y);
                    // Two points in one bin (the model's bins may be finer): the nearer is kept, as the model keeps it.
                    let slot = &mut bytes[start + kind * RADIAL_BINS + bin];
                    *slot = if *slot == 0 { steps } else { (*slot).min(steps) };
                }
            }
        }
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_sim::referee::TeamSide;
    use cmpack_sim::simulated_match::{PostureFrame, RadialRecord, RobotFrame, RobotTruth};

    /// Each kind's name and its points in the robot frame.
    type KindPoints<'a> = Vec<(&'a str, Vec<[f64; 2]>)>;

    fn robot(radial: Option<KindPoints>) -> RobotFrame {
        RobotFrame {
            truth: RobotTruth { team: TeamSide::Home, player: 2, x: 0.0, y: 0.0, theta: 0.0, penalised: false },
            posture: PostureFrame { body_height: 0.1, body_pitch: 0.0, head_tilt: 0.0, head_pan: 0.0, head_roll: 0.0 },
            belief: None,
            ball_belief: None,
            sees_ball: false,
            role: "chasing".to_owned(),
            support: None,
            radial: radial.map(|kinds| RadialRecord {
                points_in_robot: kinds.into_iter().map(|(kind, points)| (kind.to_owned(), points)).collect(),
            }),
        }
    }

    #[test]
    fn the_frames_that_keep_a_radial_model_are_written_bin_by_bin() {
        let frame = |t: f64, robots| MatchFrame { t, ball: [0.0, 0.0], ball_held_by: None, robots };
        let wall = vec![[1.0, 0.0], [0.0, -0.5], [0.0, -0.6]];
        let frames = vec![
            frame(0.04, vec![robot(Some(vec![("wall", wall), ("ball", vec![[0.25, 0.25]])])), robot(Some(vec![]))]),
            frame(0.08, vec![robot(None), robot(None)]),
            frame(0.12, vec![robot(Some(vec![("yellow_goal", vec![[-40.0, 0.0]])])), robot(None)]),
        ];
        let bytes = encode_radial_points(&frames, 2).unwrap();
        let per_robot = RADIAL_KINDS.len() * RADIAL_BINS;
        assert_eq!(bytes.len(), 2 * (4 + 2 * per_robot), "two kept frames");
        assert_eq!(bytes[..4], 0_u32.to_le_bytes());
        let first = &bytes[4..4 + per_robot];
        let at = |robot: &[u8], kind: SonarObjectKind, bin: usize| robot[kind.index() * RADIAL_BINS + bin];
        assert_eq!(at(first, SonarObjectKind::Wall, 0), 50, "1 m ahead, in 2 cm steps");
        assert_eq!(at(first, SonarObjectKind::Wall, 54), 25, "right of the robot: the nearer of two");
        assert_eq!(at(first, SonarObjectKind::Ball, 9), (0.125_f64.sqrt() / 0.02).round() as u8, "45 degrees left");
        assert_eq!(first.iter().filter(|&&steps| steps != 0).count(), 3);
        assert!(bytes[4 + per_robot..4 + 2 * per_robot].iter().all(|&steps| steps == 0), "an empty model");
        let third = &bytes[8 + 2 * per_robot..];
        assert_eq!(bytes[4 + 2 * per_robot..8 + 2 * per_robot], 2_u32.to_le_bytes());
        assert_eq!(at(third, SonarObjectKind::YellowGoal, 36), 255, "behind, farther than the steps reach");
        let unknown = vec![frame(0.04, vec![robot(Some(vec![("goalpost", vec![[1.0, 0.0]])])), robot(None)])];
        let error = encode_radial_points(&unknown, 2).unwrap_err();
        assert_eq!(error.to_string(), "the radial model at 0.04 s holds points of the unknown kind \"goalpost\"");
    }
}
