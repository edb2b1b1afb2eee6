//! A camera frame as the record keeps it, for the one robot whose camera a match records: the
//! colour classes its vision found in each pixel (row by row, as runs of one class) and the box in
//! the image of each thing it recognised. That is the robot's view as its vision had it, a few
//! kilobytes a frame, where the image itself (sensor noise and all) would be ten times that.

use cmpack_vision::objects::Percepts;
use cmpack_vision::{RegionId, Segmentation};
use serde::{Deserialize, Serialize};

use crate::simulated_match::PlayerId;

/// One recognised thing in a camera frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PerceptBox {
    /// What kind it is: `ball`, `marker`, `goal` or `robot`.
    pub kind: String,
    /// What it is, in a few words: "ball", "pink/yellow", "yellow goal", "red robot".
    pub label: String,
    /// The box of its regions: left, top, right, bottom, pixels (inclusive).
    pub bounds: [u16; 4],
}

/// One camera frame of the recorded robot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CameraFrame {
    /// Match time, seconds (a recorded frame's).
    pub t: f64,
    /// Whose camera it is.
    pub player: PlayerId,
    /// The image's width, pixels.
    pub width: u16,
    /// The image's height, pixels.
    pub height: u16,
    /// The colour-class map, row by row from the top, as runs: the class's index and the run's length.
    pub class_runs: Vec<(u8, u32)>,
    /// What the vision recognised.
    pub percepts: Vec<PerceptBox>,
}

impl CameraFrame {
    /// The record of what `segmentation` and `percepts` made of robot `player`'s frame at `t`.
    pub fn of_vision(t: f64, player: PlayerId, segmentation: &Segmentation, percepts: &Percepts) -> Self {
        let mut class_runs: Vec<(u8, u32)> = Vec::new();
        for &class in segmentation.color_map() {
            match class_runs.last_mut() {
                Some((last, length)) if *last == class => *length += 1,
                _ => class_runs.push((class, 1)),
            }
        }
        let mut boxes = Vec::new();
        let mut add = |kind: &str, label: String, found: Option<[u16; 4]>| {
            if let Some(bounds) = found {
                boxes.push(PerceptBox { kind: kind.to_owned(), label, bounds });
            }
        };
        if let Some(ball) = &percepts.ball {
            add("ball", "ball".to_owned(), bounds_of(segmentation, &ball.region_ids));
        }
        for marker in &percepts.markers {
            let label = format!("{}/{}", marker.top.name(), marker.bottom.name());
            add("marker", label, bounds_of(segmentation, &marker.object.region_ids));
        }
        for goal in &percepts.goals {
            let parts = [&goal.center, &goal.left_edge, &goal.right_edge];
            let regions: Vec<RegionId> = parts.into_iter().flatten().flat_map(|part| part.region_ids.clone()).collect();
            add("goal", format!("{} goal", goal.color.name()), bounds_of(segmentation, &regions));
        }
        for robot in &percepts.robots {
            add("robot", format!("{} robot", robot.team.name()), bounds_of(segmentation, &robot.object.region_ids));
        }
        Self {
            t,
            player,
            width: segmentation.width() as u16,
            height: segmentation.height() as u16,
            class_runs,
            percepts: boxes,
        }
    }
}

/// The box round the regions `ids` of `segmentation` (left, top, right, bottom), if there are any.
fn bounds_of(segmentation: &Segmentation, ids: &[RegionId]) -> Option<[u16; 4]> {
    ids.iter().map(|&id| segmentation.region(id)).fold(None, |bounds, region| {
        let [left, top, right, bottom] = bounds.unwrap_or([u16::MAX, u16::MAX, 0, 0]);
        Some([left.min(region.x1), top.min(region.y1), right.max(region.x2), bottom.max(region.y2)])
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::referee::TeamSide;
    use crate::render::shipped_segmenter;
    use cmpack_geometry::Point3;
    use cmpack_vision::SegmenterOptions;
    use cmpack_vision::objects::VisualObject;

    #[test]
    fn a_frame_keeps_its_classes_as_runs_and_the_ball_as_the_box_of_its_regions() {
        let segmenter = shipped_segmenter(SegmenterOptions::default()).unwrap();
        let (green, orange) =
            (segmenter.classes().index_of("green").unwrap(), segmenter.classes().index_of("orange").unwrap());
        let (width, height) = (8, 6);
        let mut color_map = vec![green; width * height];
        for y in 2..5 {
            for x in 3..6 {
                color_map[y * width + x] = orange;
            }
        }
        let mut segmentation = Segmentation::new();
        segmenter.segment_color_map(&color_map, width, height, &mut segmentation);
        let ball = VisualObject {
            position_in_robot: Point3::new(1.0, 0.0, 0.04),
            distance: 1.0,
            bearing: 0.0,
            left_angle: 0.01,
            right_angle: -0.01,
            confidence: 1.0,
            region_ids: segmentation.region_ids_of(orange).to_vec(),
        };
        let percepts = Percepts { ball: Some(ball), ..Percepts::default() };
        let player = PlayerId { team: TeamSide::Home, player: 3 };
        let view = CameraFrame::of_vision(2.0, player, &segmentation, &percepts);
        assert_eq!((view.width, view.height), (8, 6));
        assert_eq!(view.class_runs[..3], [(green, 19), (orange, 3), (green, 5)], "row by row across the rows' ends");
        let pixels: u32 = view.class_runs.iter().map(|(_, length)| length).sum();
        assert_eq!(pixels, 48);
        assert_eq!(view.percepts, [PerceptBox { kind: "ball".into(), label: "ball".into(), bounds: [3, 2, 5, 4] }]);
    }
}
