//! The noise of the ball and the other robots in modelled perception: per kind, the range out to
//! which the vision reports it at all, how often it reports one in view within that range, and the
//! deviations of the range and bearing it measures. Fitted from what the vision reports on rendered
//! views (`cmpack fit perception`); the shipped `config/sim/perception.toml` holds the fit. The
//! landmarks' noise is the localization's observation model.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use cmpack_localization::DistanceDeviation;
use serde::{Deserialize, Serialize};

/// The noise of one kind of object.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectNoise {
    /// Fraction of the objects in view within `max_range` that the vision reports.
    pub detection_rate: f64,
    /// Objects in view farther than this are not reported, metres.
    pub max_range: f64,
    /// Deviation of the measured ground range, metres, by the true range.
    pub range: DistanceDeviation,
    /// Deviation of the measured bearing, radians, by the true range.
    pub bearing: DistanceDeviation,
}

impl ObjectNoise {
    fn validate(&self, field: &str) -> Result<(), InvalidField> {
        checks::fraction(&format!("{field}.detection_rate"), self.detection_rate)?;
        checks::non_negative(&format!("{field}.max_range"), self.max_range)?;
        self.range.validate(&format!("{field}.range"))?;
        self.bearing.validate(&format!("{field}.bearing"))
    }
}

/// The noise of the ball and of the robots.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PerceptionNoise {
    /// The ball.
    pub ball: ObjectNoise,
    /// Robots of either team.
    pub robot: ObjectNoise,
}

impl Default for PerceptionNoise {
    /// The fit shipped in `config/sim/perception.toml` (`cmpack fit perception --frames 12000 --seed 0`).
    fn default() -> Self {
        Self {
            ball: ObjectNoise {
                detection_rate: 0.9985798816568048,
                max_range: 3.5,
                range: DistanceDeviation {
                    fixed: 0.0016938104840113126,
                    per_metre: 0.0,
                    per_square_metre: 0.006012064284121997,
                    inverse: 0.00016716160309060494,
                },
                bearing: DistanceDeviation {
                    fixed: 0.0001,
                    per_metre: 0.0,
                    per_square_metre: 0.000052870721674907415,
                    inverse: 0.0015032095998451702,
                },
            },
            robot: ObjectNoise {
                detection_rate: 0.9679461812425801,
                max_range: 4.0,
                range: DistanceDeviation {
                    fixed: 0.05342571996279068,
                    per_metre: 0.21300923110170164,
                    per_square_metre: 0.0,
                    inverse: 0.0,
                },
                bearing: DistanceDeviation {
                    fixed: 0.0031195092995286045,
                    per_metre: 0.0005536386885461307,
                    per_square_metre: 0.0,
                    inverse: 0.06490449967714601,
                },
            },
        }
    }
}

impl PerceptionNoise {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Checks every rate is a fraction, every range zero or more and every deviation positive.
    pub fn validate(&self) -> Result<(), InvalidField> {
        self.ball.validate("ball")?;
        self.robot.validate("robot")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_pass_and_bad_values_name_their_key() {
        assert!(PerceptionNoise::default().validate().is_ok());
        let mut bad = PerceptionNoise::default();
        bad.robot.max_range = -1.0;
        assert_eq!(bad.validate().unwrap_err().field, "robot.max_range");
        bad = PerceptionNoise::default();
        bad.ball.bearing.fixed = 0.0;
        assert_eq!(bad.validate().unwrap_err().field, "ball.bearing.fixed");
        assert!(toml::from_str::<PerceptionNoise>("[ball]\ndetection_rate = 0.5\n").is_err(), "a kind is given whole");
    }

    #[test]
    fn the_shipped_file_holds_the_defaults_and_a_bad_value_is_reported_at_its_line() {
        let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/sim/perception.toml");
        assert_eq!(PerceptionNoise::from_toml_file(&shipped).unwrap(), PerceptionNoise::default());
        let directory = std::env::temp_dir().join(format!("cmpack-perception-noise-{}", std::process::id()));
        std::fs::create_dir_all(&directory).unwrap();
        let path = directory.join("perception.toml");
        let deviation = "{ fixed = 0.01 }";
        let text =
            format!("[robot]\ndetection_rate = 1.5\nmax_range = 3\nrange = {deviation}\nbearing = {deviation}\n");
        std::fs::write(&path, text).unwrap();
        let message = PerceptionNoise::from_toml_file(&path).unwrap_err().to_string();
        assert!(message.contains("perception.toml:2") && message.contains("robot.detection_rate"), "{message}");
        std::fs::remove_dir_all(&directory).unwrap();
    }
}
