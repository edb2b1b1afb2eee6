//! PCBL's constants, with defaults; `config/localization/pcbl.toml` writes them out.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use serde::{Deserialize, Serialize};

/// The constants of Probabilistic Constraint-Based Landmark Localization (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PcblParameters {
    /// Length of the range constraint's Gaussian along the circle, as a deviation per metre of
    /// range: the tangent stands in for the circle only near the point where it touches.
    pub range_along_per_metre: f64,
    /// Length of the bearing constraint's Gaussian along its line, as a deviation per metre of distance.
    pub bearing_along_per_metre: f64,
    /// The least distance from the landmark at which a bearing line's thickness is taken, metres.
    pub min_bearing_distance: f64,
    /// An observation disagrees with the prior when its range or bearing is farther from the
    /// predicted one than this many standard deviations (of prediction and measurement together).
    pub teleport_gate: f64,
    /// After this many frames in a row with a disagreeing observation, the robot is taken to have been moved.
    pub teleport_frames: u32,
    /// When the robot was moved, the position deviation is raised to at least this, metres.
    pub teleport_position_deviation: f64,
    /// When the robot was moved, the heading deviation is raised to at least this, radians.
    pub teleport_heading_deviation: f64,
}

impl Default for PcblParameters {
    fn default() -> Self {
        Self {
            range_along_per_metre: 1.0,
            bearing_along_per_metre: 1.0,
            min_bearing_distance: 0.1,
            teleport_gate: 4.0,
            teleport_frames: 3,
            teleport_position_deviation: 1.0,
            teleport_heading_deviation: 1.0,
        }
    }
}

impl PcblParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Every constant must be positive (the frame count at least one).
    pub fn validate(&self) -> Result<(), InvalidField> {
        for (field, value) in [
            ("range_along_per_metre", self.range_along_per_metre),
            ("bearing_along_per_metre", self.bearing_along_per_metre),
            ("min_bearing_distance", self.min_bearing_distance),
            ("teleport_gate", self.teleport_gate),
            ("teleport_position_deviation", self.teleport_position_deviation),
            ("teleport_heading_deviation", self.teleport_heading_deviation),
        ] {
            checks::positive(field, value)?;
        }
        if self.teleport_frames == 0 {
            return Err(InvalidField::new("teleport_frames", "0 must be at least 1"));
        }
        Ok(())
    }
}
