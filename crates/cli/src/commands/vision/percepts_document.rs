//! The JSON form of what the high-level vision saw in one frame (`cmpack see -o`).

use cmpack_field::{Field, FieldColor};
use cmpack_vision::objects::{Percepts, VisualObject};
use serde::Serialize;

/// One object in JSON: robot-frame position (metres), distance, bearing and angles (radians), confidence, regions.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObjectRecord {
    /// [x, y, z] in the robot frame.
    pub position: [f64; 3],
    /// Ground distance from the robot-frame origin.
    pub distance: f64,
    /// Bearing from the robot-frame origin.
    pub bearing: f64,
    /// Bearing of the leftmost extent.
    pub left_angle: f64,
    /// Bearing of the rightmost extent.
    pub right_angle: f64,
    /// In [0, 1].
    pub confidence: f64,
    /// The region ids it was made from.
    pub regions: Vec<u32>,
}

impl From<&VisualObject> for ObjectRecord {
    fn from(object: &VisualObject) -> Self {
        Self {
            position: object.position_in_robot.coords.into(),
            distance: object.distance,
            bearing: object.bearing,
            left_angle: object.left_angle,
            right_angle: object.right_angle,
            confidence: object.confidence,
            regions: object.region_ids.clone(),
        }
    }
}

/// A marker in JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MarkerRecord {
    /// `"TOP/BOTTOM"` colour names, e.g. `"pink/yellow"`.
    pub id: String,
    /// The name of the field's marker with that band order, if one has it.
    pub marker: Option<String>,
    /// Where.
    #[serde(flatten)]
    pub object: ObjectRecord,
    /// A band touches the top or bottom of the image (the distance may be off).
    pub cut_at_top_or_bottom: bool,
    /// A band touches the left or right of the image (the bearing may be off).
    pub cut_at_side: bool,
}

/// A goal in JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GoalRecord {
    /// Its colour.
    pub color: FieldColor,
    /// Its centre.
    pub center: Option<ObjectRecord>,
    /// Its left edge.
    pub left_edge: Option<ObjectRecord>,
    /// Its right edge.
    pub right_edge: Option<ObjectRecord>,
}

/// A robot in JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RobotRecord {
    /// Its uniform colour.
    pub team: FieldColor,
    /// Where.
    #[serde(flatten)]
    pub object: ObjectRecord,
}

/// Everything seen in one frame, in JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PerceptsDocument {
    /// The ball, or null.
    pub ball: Option<ObjectRecord>,
    /// The markers.
    pub markers: Vec<MarkerRecord>,
    /// The goals.
    pub goals: Vec<GoalRecord>,
    /// The robots.
    pub robots: Vec<RobotRecord>,
}

impl PerceptsDocument {
    /// The document of `percepts`, naming markers after `field`'s.
    pub fn new(percepts: &Percepts, field: &Field) -> Self {
        Self {
            ball: percepts.ball.as_ref().map(ObjectRecord::from),
            markers: percepts
                .markers
                .iter()
                .map(|marker| MarkerRecord {
                    id: format!("{}/{}", marker.top.name(), marker.bottom.name()),
                    marker: marker.marker_index.and_then(|index| field.markers.get(index)).map(|m| m.name.clone()),
                    object: ObjectRecord::from(&marker.object),
                    cut_at_top_or_bottom: marker.cut_at_top_or_bottom,
                    cut_at_side: marker.cut_at_side,
                })
                .collect(),
            goals: percepts
                .goals
                .iter()
                .map(|goal| GoalRecord {
                    color: goal.color,
                    center: goal.center.as_ref().map(ObjectRecord::from),
                    left_edge: goal.left_edge.as_ref().map(ObjectRecord::from),
                    right_edge: goal.right_edge.as_ref().map(ObjectRecord::from),
                })
                .collect(),
            robots: percepts
                .robots
                .iter()
                .map(|robot| RobotRecord { team: robot.team, object: ObjectRecord::from(&robot.object) })
                .collect(),
        }
    }
}
