//! How far a landmark observation can be trusted: a range and a bearing deviation per landmark
//! kind, each a function of distance, and how often a landmark in view
//! is reported at all. Fitted from what the vision measures on rendered frames
//! (`cmpack fit observations`); the shipped `config/localization/observations.toml` holds the fit.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use cmpack_field::LandmarkKind;
use serde::{Deserialize, Serialize};

/// The least distance at which a deviation is evaluated, metres: keeps the inverse term finite.
pub const MIN_DEVIATION_DISTANCE: f64 = 0.1;

/// A standard deviation as a function of distance `d`:
/// `fixed + per_metre * d + per_square_metre * d^2 + inverse / d`. Terms left out of a file are 0.
/// A range's error from pixel steps grows with the square of the distance; a bearing's error from
/// a sideways offset of the point measured shrinks with distance as `inverse / d`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DistanceDeviation {
    /// The part that does not depend on distance (metres for ranges, radians for bearings).
    pub fixed: f64,
    /// The part per metre of distance.
    #[serde(default)]
    pub per_metre: f64,
    /// The part per square metre of distance.
    #[serde(default)]
    pub per_square_metre: f64,
    /// The part that falls off as one over the distance (a sideways offset, metres, for bearings).
    #[serde(default)]
    pub inverse: f64,
}

impl DistanceDeviation {
    /// A deviation of `fixed` plus `per_metre` per metre.
    pub const fn linear(fixed: f64, per_metre: f64) -> Self {
        Self { fixed, per_metre, per_square_metre: 0.0, inverse: 0.0 }
    }

    /// The deviation at `distance` metres (taken as at least [`MIN_DEVIATION_DISTANCE`]).
    pub fn at(&self, distance: f64) -> f64 {
        let distance = distance.max(MIN_DEVIATION_DISTANCE);
        self.fixed + distance * (self.per_metre + distance * self.per_square_metre) + self.inverse / distance
    }

    /// `fixed` positive, every other term zero or more; `field` prefixes the names.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        checks::positive(&format!("{field}.fixed"), self.fixed)?;
        checks::non_negative(&format!("{field}.per_metre"), self.per_metre)?;
        checks::non_negative(&format!("{field}.per_square_metre"), self.per_square_metre)?;
        checks::non_negative(&format!("{field}.inverse"), self.inverse)
    }
}

/// The noise of one kind of landmark.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LandmarkNoise {
    /// Deviation of the measured ground range, metres, by the true range.
    pub range: DistanceDeviation,
    /// Deviation of the measured bearing, radians, by the true range.
    pub bearing: DistanceDeviation,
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
    /// The fit shipped in `config/localization/observations.toml`
    /// (`cmpack fit observations --frames 4000 --seed 0`).
    fn default() -> Self {
        Self {
            marker: LandmarkNoise {
                range: DistanceDeviation {
                    fixed: 0.0001,
                    per_metre: 0.0,
                    per_square_metre: 0.005326634750462613,
                    inverse: 0.006628743399495243,
                },
                bearing: DistanceDeviation {
                    fixed: 0.0001,
                    per_metre: 0.0,
                    per_square_metre: 0.0000027004744923843124,
                    inverse: 0.00078348185440364,
                },
                detection_rate: 0.8748335552596538,
            },
            goal_edge: LandmarkNoise {
                range: DistanceDeviation {
                    fixed: 0.0001,
                    per_metre: 0.0,
                    per_square_metre: 0.01428417988526315,
                    inverse: 0.0,
                },
                bearing: DistanceDeviation {
                    fixed: 0.001175914152431967,
                    per_metre: 0.0001581630437410083,
                    per_square_metre: 0.0,
                    inverse: 0.0,
                },
                detection_rate: 0.8050065876152833,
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
