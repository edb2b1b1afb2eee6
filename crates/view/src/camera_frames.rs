//! The recorded robot's camera as the page shows it: each camera frame's colour-class map as runs
//! and the boxes of what its vision recognised, in little-endian bytes, frame after frame: the
//! index of the recorded frame of its time (u32), the number of runs (u16), each run's class
//! (u8) and length (u16), the number of boxes (u8), and each box's label (u8, an index into
//! [`CameraMeta::labels`]) and its left, top, right and bottom (u16 each, pixels).

use cmpack_sim::replay::Replay;
use cmpack_sim::simulated_match::CameraFrame;
use cmpack_vision::ColorClasses;
use serde::Serialize;

use crate::ViewError;

/// What the page knows of the recorded camera besides its frames.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CameraMeta {
    /// The recorded robot's index in the header's order.
    pub robot: usize,
    /// The image's width and height, pixels.
    pub size: [u16; 2],
    /// How many camera frames there are.
    pub count: usize,
    /// Each colour class's name and the colour it is shown in, by class index.
    pub classes: Vec<(String, [u8; 3])>,
    /// Each box label's kind and words, as the boxes index them.
    pub labels: Vec<(String, String)>,
}

/// The recorded camera of `replay`, its classes those `classes` gives (asked for only when there
/// is a camera): the page's document part and its bytes, or `None` when the match recorded no
/// camera.
pub fn encode_camera_frames(
    replay: &Replay,
    classes: impl FnOnce() -> Result<ColorClasses, ViewError>,
) -> Result<Option<(CameraMeta, Vec<u8>)>, ViewError> {
    let Some(first) = replay.record.camera.first() else { return Ok(None) };
    let classes = classes()?;
    let robot = replay.header.players.iter().position(|id| *id == first.player).ok_or_else(|| {
        ViewError::Replay(format!(
            "the recorded camera is player {}'s, whom the header does not list",
            first.player.player
        ))
    })?;
    let mut meta = CameraMeta {
        robot,
        size: [first.width, first.height],
        count: replay.record.camera.len(),
        classes: classes.iter().map(|class| (class.name.clone(), class.display_rgb)).collect(),
        labels: Vec::new(),
    };
    let frames = &replay.record.frames;
    let mut bytes = Vec::new();
    for view in &replay.record.camera {
        check_view(view, first)?;
        // The recorded frame of its time (the last at or before it).
        let index = frames.partition_point(|frame| frame.t <= view.t + 1e-9).saturating_sub(1);
        bytes.extend_from_slice(&u32::try_from(index).unwrap_or(u32::MAX).to_le_bytes());
        let runs = u16::try_from(view.class_runs.len())
            .map_err(|_| ViewError::Replay(format!("the camera frame at {} s has too many runs", view.t)))?;
        bytes.extend_from_slice(&runs.to_le_bytes());
        for &(class, length) in &view.class_runs {
            bytes.push(class);
            bytes.extend_from_slice(&(length as u16).to_le_bytes());
        }
        let boxes = u8::try_from(view.percepts.len())
            .map_err(|_| ViewError::Replay(format!("the camera frame at {} s has too many percepts", view.t)))?;
        bytes.push(boxes);
        for percept in &view.percepts {
            let label = (percept.kind.clone(), percept.label.clone());
            let index = match meta.labels.iter().position(|known| *known == label) {
                Some(index) => index,
                None => {
                    meta.labels.push(label);
                    meta.labels.len() - 1
                }
            };
            bytes.push(u8::try_from(index).map_err(|_| ViewError::Replay("more than 256 kinds of percept".into()))?);
            for bound in percept.bounds {
                bytes.extend_from_slice(&bound.to_le_bytes());
            }
        }
    }
    Ok(Some((meta, bytes)))
}

/// A camera frame must be the first's robot's and size, its runs covering its image exactly.
fn check_view(view: &CameraFrame, first: &CameraFrame) -> Result<(), ViewError> {
    if view.player != first.player || (view.width, view.height) != (first.width, first.height) {
        return Err(ViewError::Replay(format!("the camera frame at {} s is another robot's or size", view.t)));
    }
    let covered: u64 = view.class_runs.iter().map(|&(_, length)| u64::from(length)).sum();
    let pixels = u64::from(view.width) * u64::from(view.height);
    if covered != pixels || view.class_runs.iter().any(|&(_, length)| length == 0 || length > u32::from(u16::MAX)) {
        return Err(ViewError::Replay(format!(
            "the camera frame at {} s has runs of {covered} pixels for an image of {pixels}",
            view.t
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_sim::referee::TeamSide;
    use cmpack_sim::replay::ReplayHeader;
    use cmpack_sim::simulated_match::{MatchFrame, MatchRecord, PerceptBox, PlayerId};
    use cmpack_vision::ColorClassSpec;

    #[test]
    fn camera_frames_are_written_run_by_run_with_their_boxes() {
        let id = PlayerId { team: TeamSide::Away, player: 2 };
        let frame = |t| MatchFrame { t, ball: [0.0, 0.0], ball_held_by: None, robots: Vec::new() };
        let ball = PerceptBox { kind: "ball".to_owned(), label: "ball".to_owned(), bounds: [1, 0, 2, 1] };
        let view = |t, runs: Vec<(u8, u32)>| CameraFrame {
            t,
            player: id,
            width: 3,
            height: 2,
            class_runs: runs,
            percepts: vec![ball.clone()],
        };
        let record = MatchRecord {
            frames: vec![frame(0.04), frame(0.08)],
            camera: vec![view(0.08, vec![(0, 1), (1, 2), (0, 3)])],
            ..MatchRecord::default()
        };
        let header = ReplayHeader::current("cmpack", "chasers", 1, "rendered", 1.0, vec![id]);
        let replay = Replay { header, record, players: Vec::new() };
        let classes = ColorClasses::new(vec![
            ColorClassSpec { name: "background".into(), display_rgb: [0, 0, 0], min_area: 0, merge_density: 0.0 },
            ColorClassSpec { name: "orange".into(), display_rgb: [255, 128, 0], min_area: 0, merge_density: 0.0 },
        ]);
        let (meta, bytes) = encode_camera_frames(&replay, || Ok(classes.clone())).unwrap().unwrap();
        assert_eq!((meta.robot, meta.size, meta.count), (0, [3, 2], 1));
        assert_eq!(meta.classes[1], ("orange".to_owned(), [255, 128, 0]));
        assert_eq!(meta.labels, [("ball".to_owned(), "ball".to_owned())]);
        let mut expected = 1_u32.to_le_bytes().to_vec();
        expected.extend([3, 0, 0, 1, 0, 1, 2, 0, 0, 3, 0]);
        expected.extend([1, 0, 1, 0, 0, 0, 2, 0, 1, 0]);
        assert_eq!(bytes, expected);
        let mut short = replay.clone();
        short.record.camera = vec![view(0.04, vec![(0, 5)])];
        let error = encode_camera_frames(&short, || Ok(classes.clone())).unwrap_err();
        assert_eq!(error.to_string(), "the camera frame at 0.04 s has runs of 5 pixels for an image of 6");
        let mut none = replay;
        none.record.camera.clear();
        assert!(encode_camera_frames(&none, || panic!("no camera, no classes asked for")).unwrap().is_none());
    }
}
