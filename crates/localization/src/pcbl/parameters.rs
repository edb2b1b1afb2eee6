//! PCBL's constants, with defaults; `config/localization/pcbl.toml` writes them out.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use serde::{Deserialize, Serialize};

/// The constants of Probabilistic Constraint-Based Landmark Localization (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PcblParameters {
    /// A range's deviation is taken as at least this fraction of the range: the vision's range
    /// errors repeat from frame to frame (a bias, a band partly hidden) where the fitted model
    /// takes them as independent.
    pub min_range_deviation_fraction: f64,
    /// A bearing's deviation is taken as at least this, radians (likewise).
    pub min_bearing_deviation: f64,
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
    /// A disagreeing observation is not fused; after this many frames in a row with one, the robot
    /// is taken to have been moved: the deviations are raised and the frame's observations fused.
    pub teleport_frames: u32,
    /// When the robot was moved, and until the belief rests on enough landmarks, the position
    /// deviation is kept at least this, metres ...
    pub teleport_position_deviation: f64,
    /// ... and the heading deviation at least this, radians.
    pub teleport_heading_deviation: f64,
    /// A belief rests on enough landmarks when this many different ones were fused since the start
    /// or the last move: one landmark's range and bearing fit a whole circle of poses.
    pub min_landmarks_to_trust: u32,
    /// The position is never believed closer than this, metres: what the model leaves out (errors
    /// that repeat from frame to frame, a range bias) would otherwise make the belief overconfident.
    pub min_position_deviation: f64,
    /// The heading is never believed closer than this, radians (likewise).
    pub min_heading_deviation: f64,
}

impl Default for PcblParameters {
    fn default() -> Self {
        Self {
            min_range_deviation_fraction: 0.1,
            min_bearing_deviation: 0.03,
            range_along_per_metre: 1.0,
            bearing_along_per_metre: 1.0,
            min_bearing_distance: 0.1,
            teleport_gate: 4.0,
            teleport_frames: 2,
            teleport_position_deviation: 1.0,
            teleport_heading_deviation: 1.0,
            min_landmarks_to_trust: 2,
            min_position_deviation: 0.04,
            min_heading_deviation: 0.03,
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
        checks::non_negative("min_range_deviation_fraction", self.min_range_deviation_fraction)?;
        checks::non_negative("min_bearing_deviation", self.min_bearing_deviation)?;
        for (field, value) in [
            ("range_along_per_metre", self.range_along_per_metre),
            ("bearing_along_per_metre", self.bearing_along_per_metre),
            ("min_bearing_distance", self.min_bearing_distance),
            ("teleport_gate", self.teleport_gate),
            ("teleport_position_deviation", self.teleport_position_deviation),
            ("teleport_heading_deviation", self.teleport_heading_deviation),
            ("min_position_deviation", self.min_position_deviation),
            ("min_heading_deviation", self.min_heading_deviation),
        ] {
            checks::positive(field, value)?;
        }
        if self.teleport_frames == 0 {
            return Err(InvalidField::new("teleport_frames", "0 must be at least 1"));
        }
        Ok(())
    }
}
