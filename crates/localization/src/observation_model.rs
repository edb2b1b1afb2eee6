//! How far a landmark observation can be trusted: a range and a bearing deviation per landmark
//! kind, each a fixed part plus a part that grows with distance, and how often a landmark in view
//! is reported at all. Fitted from what the vision measures on rendered frames
//! (`cmpack fit observations`); the shipped `config/localization/observations.toml` holds the fit.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use cmpack_field::LandmarkKind;
use serde::{Deserialize, Serialize};

/// A standard deviation that grows linearly with distance: `fixed + per_metre * distance`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearDeviation {
    /// The part at zero distance (metres for ranges, radians for bearings).
    pub fixed: f64,
    /// The part per metre of distance (a fraction for ranges, radians per metre for bearings).
    pub per_metre: f64,
}

impl LinearDeviation {
    /// The deviation at `distance` metres.
    pub fn at(&self, distance: f64) -> f64 {
        self.fixed + self.per_metre * distance.max(0.0)
    }

    fn validate(&self, field: &str) -> Result<(), InvalidField> {
        checks::positive(&format!("{field}.fixed"), self.fixed)?;
        checks::non_negative(&format!("{field}.per_metre"), self.per_metre)
    }
}

/// The noise of one kind of landmark.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LandmarkNoise {
    /// Deviation of the measured ground range, metres, by the true range.
    pub range: LinearDeviation,
    /// Deviation of the measured bearing, radians, by the true range.
    pub bearing: LinearDeviation,
    /// Fraction of the landmarks fully in view that the vision reports (for modelled perception).
    pub detection_rate: f64,
}

impl LandmarkNoise {
    fn validate(&self, field: &str) -> Result<(), InvalidField> {
        self.range.validate(&format!("{field}.range"))?;
        self.bearing.validate(&format!("{field}.bearing"))?;
        checks::fraction(&format!("{field}.detection_rate"), self.detection_rate)
    }
}

/// The observation model of every landmark kind.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ObservationModel {
    /// The six two-band markers.
    pub marker: LandmarkNoise,
    /// The four goal edges.
    pub goal_edge: LandmarkNoise,
}

impl Default for ObservationModel {
    /// The fit shipped in `config/localization/observations.toml`.
    fn default() -> Self {
        Self {
            marker: LandmarkNoise {
                range: LinearDeviation { fixed: 0.004, per_metre: 0.012 },
                bearing: LinearDeviation { fixed: 0.0015, per_metre: 0.0005 },
                detection_rate: 0.97,
            },
            goal_edge: LandmarkNoise {
                range: LinearDeviation { fixed: 0.01, per_metre: 0.03 },
                bearing: LinearDeviation { fixed: 0.003, per_metre: 0.001 },
                detection_rate: 0.87,
            },
        }
    }
}

impl ObservationModel {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Checks every deviation is positive and every rate a fraction.
    pub fn validate(&self) -> Result<(), InvalidField> {
        self.marker.validate("marker")?;
        self.goal_edge.validate("goal_edge")
    }

    /// The noise of landmarks of `kind`.
    pub fn noise(&self, kind: LandmarkKind) -> &LandmarkNoise {
        match kind {
            LandmarkKind::Marker => &self.marker,
            LandmarkKind::GoalLeftEdge | LandmarkKind::GoalRightEdge => &self.goal_edge,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deviations_grow_with_distance_and_bad_values_name_their_key() {
        let model = ObservationModel::default();
        assert!(model.validate().is_ok());
        let marker = model.noise(LandmarkKind::Marker);
        assert!(marker.range.at(2.0) > marker.range.at(1.0));
        assert_eq!(model.noise(LandmarkKind::GoalRightEdge), &model.goal_edge);
        let mut bad = model;
        bad.goal_edge.bearing.fixed = 0.0;
        assert_eq!(bad.validate().unwrap_err().field, "goal_edge.bearing.fixed");
        let text = "[marker]\ndetection_rate = 0.5\n";
        assert!(
            toml::from_str::<ObservationModel>(text).is_err(),
            "a partial kind must be refused, not half-defaulted"
        );
    }
}
