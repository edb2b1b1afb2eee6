//! How the localization evaluation walks, looks, slips and is carried off, and how it scores;
//! with defaults, which `config/eval/localization.toml` writes out.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use serde::{Deserialize, Serialize};

use cmpack_agent::HeadScan;

use crate::WalkSlip;

/// The evaluation's constants (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LocalizationEvalParameters {
    /// The robot is picked up and put down elsewhere this often, seconds.
    pub kidnap_interval: f64,
    /// ... at least this far from where it was, metres.
    pub kidnap_min_distance: f64,
    /// Walk targets and kidnap places keep at least this far inside the carpet's edges, metres.
    pub field_margin: f64,
    /// A waypoint counts as reached within this distance, metres.
    pub waypoint_radius: f64,
    /// Slowest and fastest walking speed asked for, m/s.
    pub min_speed: f64,
    /// See `min_speed`.
    pub max_speed: f64,
    /// How hard the robot turns towards the heading it wants, rad/s per radian.
    pub turn_gain: f64,
    /// Fraction of waypoints walked to sideways or backwards rather than facing them.
    pub sideways_fraction: f64,
    /// How the head scans.
    pub head_scan: HeadScan,
    /// An estimate has converged when within this distance of the truth, metres ...
    pub converged_position: f64,
    /// ... and within this heading, radians ...
    pub converged_heading: f64,
    /// ... for this long without leaving, seconds.
    pub converged_hold: f64,
    /// Errors "while walking" leave out this long after the start and after each kidnap, seconds.
    pub settle_time: f64,
    /// How the walk slips.
    pub slip: WalkSlip,
}

impl Default for LocalizationEvalParameters {
    fn default() -> Self {
        Self {
            kidnap_interval: 20.0,
            kidnap_min_distance: 1.5,
            field_margin: 0.3,
            waypoint_radius: 0.2,
            min_speed: 0.1,
            max_speed: 0.2,
            turn_gain: 1.5,
            sideways_fraction: 0.25,
            head_scan: HeadScan::default(),
            converged_position: 0.3,
            converged_heading: 15f64.to_radians(),
            converged_hold: 1.0,
            settle_time: 5.0,
            slip: WalkSlip::default(),
        }
    }
}

impl LocalizationEvalParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Times, distances and speeds positive; fractions in [0, 1]; speeds in order.
    pub fn validate(&self) -> Result<(), InvalidField> {
        for (field, value) in [
            ("kidnap_interval", self.kidnap_interval),
            ("kidnap_min_distance", self.kidnap_min_distance),
            ("waypoint_radius", self.waypoint_radius),
            ("min_speed", self.min_speed),
            ("max_speed", self.max_speed),
            ("turn_gain", self.turn_gain),
            ("converged_position", self.converged_position),
            ("converged_heading", self.converged_heading),
        ] {
            checks::positive(field, value)?;
        }
        for (field, value) in [
            ("field_margin", self.field_margin),
            ("converged_hold", self.converged_hold),
            ("settle_time", self.settle_time),
        ] {
            checks::non_negative(field, value)?;
        }
        checks::fraction("sideways_fraction", self.sideways_fraction)?;
        if self.min_speed > self.max_speed {
            return Err(InvalidField::new("min_speed", format!("{} must not exceed max_speed", self.min_speed)));
        }
        self.head_scan.validate("head_scan")?;
        self.slip.validate("slip")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_holds_the_defaults_and_bad_values_name_their_key() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/eval/localization.toml");
        assert_eq!(LocalizationEvalParameters::from_toml_file(&path).unwrap(), LocalizationEvalParameters::default());
        let slow = LocalizationEvalParameters { min_speed: 0.3, ..LocalizationEvalParameters::default() };
        assert_eq!(slow.validate().unwrap_err().field, "min_speed");
        let mut still = LocalizationEvalParameters::default();
        still.head_scan.sweep_time = 0.0;
        assert_eq!(still.validate().unwrap_err().field, "head_scan.sweep_time");
    }
}
