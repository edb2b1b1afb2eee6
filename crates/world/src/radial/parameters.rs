//! The radial model's parameters, with defaults; a TOML file overrides any of them and may not add others.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, read_validated_toml_file};
use cmpack_vision::sonar::line_count;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The radial model's parameters (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RadialParameters {
    /// Width of an angle bin, radians: the visual sonar's line spacing (5 deg), so each line has its bin.
    pub bin_spacing: f64,
    /// Entries not seen again for longer than this are forgotten, seconds of simulation time.
    pub max_age: f64,
    /// Two formerly adjacent readings are joined by a straight line after a motion only when they are
    /// at most this far apart, metres (farther apart they are taken to be two different things).
    pub max_fill_gap: f64,
    /// A line erases an entry only when it lies inside the line's seen stretch by more than this
    /// fraction of its distance, so that readings at the edge of what a line sees (a wall where the
    /// line leaves the image, a distance that wavers by a pixel) are kept.
    pub erase_margin: f64,
}

impl Default for RadialParameters {
    fn default() -> Self {
        Self { bin_spacing: 5f64.to_radians(), max_age: 4.0, max_fill_gap: 0.5, erase_margin: 0.05 }
    }
}

/// A radial-model parameter out of its range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RadialParameterError {
    /// The bin spacing does not divide a full turn.
    #[error("bin_spacing = {0} rad must be positive and divide a full turn (2 pi) into a whole number of bins")]
    BinSpacing(f64),
    /// The erase margin is not a fraction in [0, 0.5).
    #[error("erase_margin = {0} must be a fraction in [0, 0.5)")]
    EraseMargin(f64),
    /// A duration or length that must be positive and finite is not.
    #[error("{name} = {value} must be positive and finite")]
    NotPositive {
        /// The parameter's name.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

impl RadialParameterError {
    /// The parameter at fault, as written in a file.
    pub fn field(&self) -> &'static str {
        match self {
            RadialParameterError::BinSpacing(_) => "bin_spacing",
            RadialParameterError::EraseMargin(_) => "erase_margin",
            RadialParameterError::NotPositive { name, .. } => name,
        }
    }
}

impl RadialParameters {
    /// Reads a TOML parameter file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, |parameters: &Self| {
            parameters.validate().map(|_| ()).map_err(|error| InvalidField::new(error.field(), error.to_string()))
        })
    }

    /// Checks every parameter's range, and gives the number of bins.
    pub fn validate(&self) -> Result<usize, RadialParameterError> {
        let bins = line_count(self.bin_spacing).ok_or(RadialParameterError::BinSpacing(self.bin_spacing))?;
        for (name, value) in [("max_age", self.max_age), ("max_fill_gap", self.max_fill_gap)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(RadialParameterError::NotPositive { name, value });
            }
        }
        if !(0.0..0.5).contains(&self.erase_margin) {
            return Err(RadialParameterError::EraseMargin(self.erase_margin));
        }
        Ok(bins)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_make_72_bins_and_bad_values_are_refused() {
        assert_eq!(RadialParameters::default().validate(), Ok(72));
        let uneven = RadialParameters { bin_spacing: 0.1, ..RadialParameters::default() };
        assert_eq!(uneven.validate(), Err(RadialParameterError::BinSpacing(0.1)));
        let ageless = RadialParameters { max_age: 0.0, ..RadialParameters::default() };
        assert!(ageless.validate().unwrap_err().to_string().contains("max_age"));
        let marginless = RadialParameters { erase_margin: -0.1, ..RadialParameters::default() };
        assert_eq!(marginless.validate(), Err(RadialParameterError::EraseMargin(-0.1)));
        let error = toml::from_str::<RadialParameters>("max_age = 2.0\nmax_ages = 1.0\n").unwrap_err();
        assert!(error.to_string().contains("unknown field"), "{error}");
    }

    #[test]
    fn the_shipped_parameter_file_holds_exactly_the_defaults() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/world/radial.toml");
        assert_eq!(RadialParameters::from_toml_file(&path).unwrap(), RadialParameters::default());
    }
}
