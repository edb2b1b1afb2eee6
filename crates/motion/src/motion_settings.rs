//! The motion state machine's tunable numbers.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, read_validated_toml_file};
use serde::{Deserialize, Serialize};

/// How the state machine moves between poses; a TOML file may set any subset.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MotionSettings {
    /// Shortest transition between two poses, seconds.
    pub transition_min_time: f64,
    /// Joint speed a transition is planned for: it lasts as long as the largest joint change
    /// needs at this rate, rad/s.
    pub transition_joint_rate: f64,
    /// Outside the walk, a paw higher than this above the ground counts as in the air, metres.
    pub contact_height: f64,
}

impl Default for MotionSettings {
    fn default() -> Self {
        Self { transition_min_time: 0.1, transition_joint_rate: 4.0, contact_height: 0.005 }
    }
}

impl MotionSettings {
    /// Reads settings from a TOML file; missing keys keep their defaults, unknown keys are errors.
    pub fn from_toml_file(path: &Path) -> Result<MotionSettings, TomlFileError> {
        read_validated_toml_file(path, MotionSettings::validate)
    }

    /// Checks that every number is usable; the error names the field.
    pub fn validate(&self) -> Result<(), InvalidField> {
        for (field, value) in [
            ("transition_min_time", self.transition_min_time),
            ("transition_joint_rate", self.transition_joint_rate),
            ("contact_height", self.contact_height),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(InvalidField::new(field, "must be a positive number"));
            }
        }
        Ok(())
    }
}
