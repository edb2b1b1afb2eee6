//! The walk engine's tunable numbers that are not part of a gait: the output rate, the report's
//! speed limits, the acceleration bounds and how gaits are chosen and blended.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, read_validated_toml_file};
use serde::{Deserialize, Serialize};

/// Walk-engine settings; a TOML file may set any subset (the rest keep these defaults).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WalkSettings {
    /// Time between output frames, seconds (the ERS-210's 8 ms).
    pub frame_period: f64,
    /// Fastest forward or backward body speed, m/s.
    pub max_forward_speed: f64,
    /// Fastest sideways body speed, m/s.
    pub max_sideways_speed: f64,
    /// Fastest turn rate, rad/s.
    pub max_turn_rate: f64,
    /// Bound on the change of forward speed, m/s^2.
    pub forward_acceleration: f64,
    /// Bound on the change of sideways speed, m/s^2.
    pub sideways_acceleration: f64,
    /// Bound on the change of turn rate, rad/s^2.
    pub turn_acceleration: f64,
    /// Fraction of its stance at which a paw passes its neutral point (0.5 = mid-stance).
    pub neutral_stance_fraction: f64,
    /// In the last this many seconds before set-down a paw keeps its target, seconds.
    pub target_freeze_time: f64,
    /// Integration steps when predicting the body's motion for foot placement.
    pub prediction_steps: u32,
    /// How long a switch between parameter sets takes, seconds.
    pub parameter_blend_time: f64,
    /// Requested turn rates above this use the large-rotation set, rad/s.
    pub large_rotation_turn_rate: f64,
}

impl Default for WalkSettings {
    fn default() -> Self {
        Self {
            frame_period: 0.008,
            max_forward_speed: 0.200,
            max_sideways_speed: 0.170,
            max_turn_rate: 2.1,
            forward_acceleration: 0.5,
            sideways_acceleration: 0.5,
            turn_acceleration: 6.0,
            neutral_stance_fraction: 0.5,
            target_freeze_time: 0.024,
            prediction_steps: 4,
            parameter_blend_time: 0.5,
            large_rotation_turn_rate: 1.2,
        }
    }
}

impl WalkSettings {
    /// Reads settings from a TOML file; missing keys keep their defaults, unknown keys are errors.
    pub fn from_toml_file(path: &Path) -> Result<WalkSettings, TomlFileError> {
        read_validated_toml_file(path, WalkSettings::validate)
    }

    /// Checks that every number is usable; the error names the field.
    pub fn validate(&self) -> Result<(), InvalidField> {
        let positive = [
            ("frame_period", self.frame_period),
            ("max_forward_speed", self.max_forward_speed),
            ("max_sideways_speed", self.max_sideways_speed),
            ("max_turn_rate", self.max_turn_rate),
            ("forward_acceleration", self.forward_acceleration),
            ("sideways_acceleration", self.sideways_acceleration),
            ("turn_acceleration", self.turn_acceleration),
            ("parameter_blend_time", self.parameter_blend_time),
            ("large_rotation_turn_rate", self.large_rotation_turn_rate),
        ];
        if let Some((field, _)) = positive.iter().find(|(_, value)| !(value.is_finite() && *value > 0.0)) {
            return Err(InvalidField::new(*field, "must be a positive number"));
        }
        if !(self.target_freeze_time.is_finite() && self.target_freeze_time >= 0.0) {
            return Err(InvalidField::new("target_freeze_time", "must be a number of seconds, zero or more"));
        }
        if !(0.0..=1.0).contains(&self.neutral_stance_fraction) {
            return Err(InvalidField::new("neutral_stance_fraction", "must be a fraction in [0, 1]"));
        }
        if self.prediction_steps == 0 {
            return Err(InvalidField::new("prediction_steps", "must be at least 1"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_config::parse_validated_toml;

    #[test]
    fn a_partial_file_keeps_the_defaults_and_bad_values_name_their_line() {
        let settings: WalkSettings =
            parse_validated_toml("turn_acceleration = 3.0\n", Path::new("s.toml"), WalkSettings::validate).unwrap();
        assert_eq!(settings.turn_acceleration, 3.0);
        assert_eq!(settings.max_forward_speed, 0.2);
        let error = parse_validated_toml::<WalkSettings>(
            "\nframe_period = -1.0\n",
            Path::new("s.toml"),
            WalkSettings::validate,
        )
        .unwrap_err()
        .to_string();
        assert_eq!(error, "s.toml:2: frame_period: must be a positive number");
    }
}
