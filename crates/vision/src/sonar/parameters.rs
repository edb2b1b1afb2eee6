//! Every tunable number of the visual sonar, with the CMPack'02 report's values as defaults; a TOML
//! file overrides any of them and may not add others.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, read_validated_toml_file};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The visual sonar's parameters (SI units: metres, radians).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SonarParameters {
    /// Angle between neighbouring scan lines around the base of the neck, radians (5 deg in the report);
    /// a whole number of them must make a full turn.
    pub line_spacing: f64,
    /// Ground distance from the base of the neck where scan lines begin, metres.
    pub min_range: f64,
    /// Ground distance where scan lines end (they also end at the image border), metres.
    pub max_range: f64,
    /// Lines shorter than this in the image, pixels, are dropped.
    pub min_line_pixels: f64,
    /// Runs along a line shorter than this many samples are noise: absorbed by the stretch before them.
    pub min_run_samples: u32,
    /// A white stretch at most this wide on the ground, metres, with green behind it, is a field line (stripe);
    /// wider, or with anything else behind it, it is the wall.
    pub stripe_max_width: f64,
}

impl Default for SonarParameters {
    fn default() -> Self {
        Self {
            line_spacing: 5f64.to_radians(),
            min_range: 0.0,
            max_range: 5.0,
            min_line_pixels: 2.0,
            min_run_samples: 2,
            stripe_max_width: 0.20,
        }
    }
}

/// A sonar parameter out of its range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SonarParameterError {
    /// The line spacing does not divide a full turn into a whole number of lines.
    #[error("line_spacing = {0} rad must be positive and divide a full turn (2 pi) into a whole number of lines")]
    LineSpacing(f64),
    /// The ranges are not `0 <= min_range < max_range`, finite.
    #[error("min_range = {min} m and max_range = {max} m must be finite with 0 <= min_range < max_range")]
    Ranges {
        /// The minimum range.
        min: f64,
        /// The maximum range.
        max: f64,
    },
    /// A length that must be positive and finite is not.
    #[error("{name} = {value} must be positive and finite")]
    NotPositive {
        /// The parameter's name.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

impl SonarParameterError {
    /// The parameter at fault, as written in a file.
    pub fn field(&self) -> &'static str {
        match self {
            SonarParameterError::LineSpacing(_) => "line_spacing",
            SonarParameterError::Ranges { .. } => "max_range",
            SonarParameterError::NotPositive { name, .. } => name,
        }
    }
}

impl SonarParameters {
    /// Reads a TOML parameter file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, |parameters: &Self| {
            parameters.validate().map_err(|error| InvalidField::new(error.field(), error.to_string()))
        })
    }

    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<(), SonarParameterError> {
        if line_count(self.line_spacing).is_none() {
            return Err(SonarParameterError::LineSpacing(self.line_spacing));
        }
        let (min, max) = (self.min_range, self.max_range);
        if !(min.is_finite() && max.is_finite() && min >= 0.0 && min < max) {
            return Err(SonarParameterError::Ranges { min, max });
        }
        for (name, value) in [("min_line_pixels", self.min_line_pixels), ("stripe_max_width", self.stripe_max_width)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(SonarParameterError::NotPositive { name, value });
            }
        }
        Ok(())
    }

    /// The number of scan lines in a full turn.
    pub fn line_count(&self) -> Result<usize, SonarParameterError> {
        line_count(self.line_spacing).ok_or(SonarParameterError::LineSpacing(self.line_spacing))
    }
}

/// `2 pi / spacing` when it is a whole number (to 1e-6) of at least 4.
pub fn line_count(spacing: f64) -> Option<usize> {
    if !(spacing.is_finite() && spacing > 0.0) {
        return None;
    }
    let turns = std::f64::consts::TAU / spacing;
    let count = turns.round();
    ((turns - count).abs() < 1e-6 && (4.0..=100_000.0).contains(&count)).then_some(count as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_make_72_lines_and_bad_values_are_named() {
        let defaults = SonarParameters::default();
        assert_eq!(defaults.validate(), Ok(()));
        assert_eq!(defaults.line_count(), Ok(72));
        let uneven = SonarParameters { line_spacing: 7f64.to_radians(), ..defaults };
        assert!(uneven.validate().unwrap_err().to_string().contains("line_spacing"));
        let inverted = SonarParameters { min_range: 2.0, max_range: 1.0, ..defaults };
        assert!(matches!(inverted.validate(), Err(SonarParameterError::Ranges { .. })));
        let stripe = SonarParameters { stripe_max_width: f64::NAN, ..defaults };
        assert!(stripe.validate().unwrap_err().to_string().contains("stripe_max_width"));
    }

    #[test]
    fn a_file_with_a_bad_value_is_refused_at_its_line() {
        let directory = std::env::temp_dir().join(format!("cmpack-sonar-parameters-{}", std::process::id()));
        std::fs::create_dir_all(&directory).unwrap();
        let path = directory.join("sonar.toml");
        std::fs::write(&path, "max_range = 3.0\nline_spacing = 0.1\n").unwrap();
        let message = SonarParameters::from_toml_file(&path).unwrap_err().to_string();
        std::fs::remove_dir_all(&directory).unwrap();
        assert!(message.contains("sonar.toml:2: line_spacing"), "{message}");
    }

    #[test]
    fn the_shipped_parameter_file_holds_exactly_the_defaults() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/vision/sonar.toml");
        assert_eq!(SonarParameters::from_toml_file(&path).unwrap(), SonarParameters::default());
    }

    #[test]
    fn unknown_keys_are_refused_and_missing_ones_keep_their_defaults() {
        let parsed: SonarParameters = toml::from_str("max_range = 3.0\n").unwrap();
        assert_eq!(parsed, SonarParameters { max_range: 3.0, ..SonarParameters::default() });
        let error = toml::from_str::<SonarParameters>("max_range = 3.0\nmax_rang = 1.0\n").unwrap_err();
        assert!(error.to_string().contains("max_rang"), "{error}");
    }
}
