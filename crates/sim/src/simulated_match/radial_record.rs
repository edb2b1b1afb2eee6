//! A robot's radial model (the CMPack'02 report, 1.4.2) as the record keeps it: for each kind of
//! object the model holds, the remembered points around the robot, in its own robot frame (the
//! ground under the neck, +x forward, +y left), metres. The record keeps it on every
//! [`RADIAL_RECORD_EVERY`]th frame: the model is a memory that changes slowly, and a match's
//! record stays small.

use std::collections::BTreeMap;

use cmpack_vision::sonar::SonarObjectKind;
use cmpack_world::RadialModel;
use serde::{Deserialize, Serialize};

use crate::simulated_match::recorded_length;

/// The record keeps the radial model on every this many frames (5 Hz at the 25 Hz record).
pub const RADIAL_RECORD_EVERY: usize = 5;

/// The radial model's points by kind name ([`SonarObjectKind::name`]); kinds with no point are left out.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct RadialRecord {
    /// Each kind's points, robot frame, x and y in metres, in the order of the model's angle bins.
    pub points_in_robot: BTreeMap<String, Vec<[f64; 2]>>,
}

impl RadialRecord {
    /// The record of `model`.
    pub fn of_model(model: &RadialModel) -> Self {
        let mut points_in_robot = BTreeMap::new();
        for kind in SonarObjectKind::ALL {
            let points: Vec<[f64; 2]> = model
                .entries_of(kind)
                .map(|(_, entry)| [entry.point_in_robot.x, entry.point_in_robot.y].map(recorded_length))
                .collect();
            if !points.is_empty() {
                points_in_robot.insert(kind.name().to_owned(), points);
            }
        }
        Self { points_in_robot }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::Point2;
    use cmpack_world::{RadialEntry, RadialParameters};

    #[test]
    fn each_kind_keeps_its_points_and_empty_kinds_are_left_out() {
        let mut model = RadialModel::new(RadialParameters::default()).unwrap();
        assert!(RadialRecord::of_model(&model).points_in_robot.is_empty());
        let wall = Point2::new(1.23456, 0.0);
        model.set(SonarObjectKind::Wall, model.bin_of(0.0), Some(RadialEntry::at(wall, 1.0)));
        model.set(SonarObjectKind::Ball, model.bin_of(1.0), Some(RadialEntry::at(Point2::new(0.3, 0.4), 1.0)));
        let record = RadialRecord::of_model(&model);
        assert_eq!(record.points_in_robot.len(), 2);
        assert_eq!(record.points_in_robot["wall"], vec![[1.2346, 0.0]]);
        assert_eq!(record.points_in_robot["ball"], vec![[0.3, 0.4]]);
        let json = serde_json::to_string(&record).unwrap();
        assert_eq!(json, r#"{"ball":[[0.3,0.4]],"wall":[[1.2346,0.0]]}"#);
        assert_eq!(serde_json::from_str::<RadialRecord>(&json).unwrap(), record);
    }
}
