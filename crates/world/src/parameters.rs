//! The world model's constants, with defaults; `config/world/world_model.toml` writes them out.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use cmpack_localization::DistanceDeviation;
use serde::{Deserialize, Serialize};

/// The world model's constants (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WorldParameters {
    /// The ball is lost when not seen for this long, seconds (about 5 s in the CMPack'02 report);
    /// then the shared ball of teammates that see it is taken.
    pub ball_lost_after: f64,
    /// The ball's position variance grows by this much a second (it may roll), square metres per second.
    pub ball_variance_per_second: f64,
    /// Deviation of the vision's ball distance, metres, by distance.
    pub ball_range_deviation: DistanceDeviation,
    /// Deviation of the vision's ball bearing, radians, by distance.
    pub ball_bearing_deviation: DistanceDeviation,
    /// A ball seen farther from the belief than this many deviations has moved: the belief starts again from it.
    pub ball_jump_gate: f64,
    /// An opponent seen within this distance of a tracked one is the same robot, metres (0.5 m in the report).
    pub opponent_match_distance: f64,
    /// How many opponents are tracked (the other team's size).
    pub opponent_count: usize,
    /// Deviation of the vision's robot distance, metres, by distance.
    pub robot_range_deviation: DistanceDeviation,
    /// Deviation of the vision's robot bearing, radians, by distance.
    pub robot_bearing_deviation: DistanceDeviation,
}

impl Default for WorldParameters {
    fn default() -> Self {
        Self {
            ball_lost_after: 5.0,
            ball_variance_per_second: 0.05,
            ball_range_deviation: DistanceDeviation::linear(0.01, 0.02),
            ball_bearing_deviation: DistanceDeviation::linear(0.005, 0.0),
            ball_jump_gate: 5.0,
            opponent_match_distance: 0.5,
            opponent_count: 4,
            robot_range_deviation: DistanceDeviation::linear(0.05, 0.2),
            robot_bearing_deviation: DistanceDeviation::linear(0.05, 0.0),
        }
    }
}

impl WorldParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Every time, rate, gate and distance positive; deviations positive at zero distance.
    pub fn validate(&self) -> Result<(), InvalidField> {
        checks::positive("ball_lost_after", self.ball_lost_after)?;
        checks::non_negative("ball_variance_per_second", self.ball_variance_per_second)?;
        checks::positive("ball_jump_gate", self.ball_jump_gate)?;
        checks::positive("opponent_match_distance", self.opponent_match_distance)?;
        if self.opponent_count == 0 {
            return Err(InvalidField::new("opponent_count", "0 must be at least 1"));
        }
        for (field, deviation) in [
            ("ball_range_deviation", self.ball_range_deviation),
            ("ball_bearing_deviation", self.ball_bearing_deviation),
            ("robot_range_deviation", self.robot_range_deviation),
            ("robot_bearing_deviation", self.robot_bearing_deviation),
        ] {
            deviation.validate(field)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_holds_the_defaults_and_bad_values_are_refused_by_name() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/world/world_model.toml");
        assert_eq!(WorldParameters::from_toml_file(&path).unwrap(), WorldParameters::default());
        let none = WorldParameters { opponent_count: 0, ..WorldParameters::default() };
        assert_eq!(none.validate().unwrap_err().field, "opponent_count");
        let mut blind = WorldParameters::default();
        blind.ball_bearing_deviation.fixed = 0.0;
        assert_eq!(blind.validate().unwrap_err().field, "ball_bearing_deviation.fixed");
    }
}
