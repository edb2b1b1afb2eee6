//! The particle filter's constants, with defaults; `config/localization/particles.toml` writes them out.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use serde::{Deserialize, Serialize};

/// The constants of Monte Carlo localization with sensor resetting (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ParticleParameters {
    /// How many particles.
    pub particles: usize,
    /// In the particles' likelihood, a range's deviation is at least this fraction of the range:
    /// a few hundred particles cannot sample a likelihood as narrow as the vision's noise.
    pub min_range_deviation_fraction: f64,
    /// In the particles' likelihood, a bearing's deviation is at least this, radians (likewise).
    pub min_bearing_deviation: f64,
    /// The chance that an observation is a misreading, explained by no pose: each observation's
    /// likelihood is `(1 - this) * exp(-z^2 / 2) + this`, so one bad report cannot wipe out the particles.
    pub outlier_probability: f64,
    /// Resample when the effective number of particles falls below this fraction of them.
    pub resample_below: f64,
    /// After resampling, each particle's position is jittered by this deviation, metres.
    pub jitter_position_deviation: f64,
    /// After resampling, each particle's heading is jittered by this deviation, radians.
    pub jitter_heading_deviation: f64,
    /// Sensor resetting: when the particles' mean likelihood of a frame (`exp(-z^2 / 2)` with `z^2`
    /// the mean over its observations) falls below this, a fraction `1 - mean / this` of them is
    /// drawn anew from the observations.
    pub reset_below_likelihood: f64,
    /// At most this fraction of the particles is drawn anew in one frame.
    pub max_reset_fraction: f64,
    /// A particle drawn from one observation is tried this many times against the frame's others,
    /// and the most likely try is kept.
    pub reset_tries: usize,
    /// The estimate is the mean of the particles in the densest square of this many cells a side
    /// on a grid of `estimate_cell` metres (the mean of all would fall between two clusters); its
    /// spread is that of all the particles about it.
    pub estimate_cells: usize,
    /// See `estimate_cells`, metres.
    pub estimate_cell: f64,
}

impl Default for ParticleParameters {
    fn default() -> Self {
        Self {
            particles: 500,
            min_range_deviation_fraction: 0.1,
            min_bearing_deviation: 0.03,
            outlier_probability: 0.05,
            resample_below: 0.5,
            jitter_position_deviation: 0.005,
            jitter_heading_deviation: 0.005,
            reset_below_likelihood: 0.05,
            max_reset_fraction: 1.0,
            reset_tries: 8,
            estimate_cells: 3,
            estimate_cell: 0.25,
        }
    }
}

impl ParticleParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Counts at least one, deviations positive, fractions in [0, 1].
    pub fn validate(&self) -> Result<(), InvalidField> {
        if self.particles == 0 || self.particles > 1_000_000 {
            return Err(InvalidField::new("particles", format!("{} must be in 1..=1000000", self.particles)));
        }
        if self.reset_tries == 0 {
            return Err(InvalidField::new("reset_tries", "0 must be at least 1"));
        }
        if self.estimate_cells == 0 {
            return Err(InvalidField::new("estimate_cells", "0 must be at least 1"));
        }
        checks::positive("estimate_cell", self.estimate_cell)?;
        checks::non_negative("min_range_deviation_fraction", self.min_range_deviation_fraction)?;
        checks::positive("min_bearing_deviation", self.min_bearing_deviation)?;
        checks::fraction("outlier_probability", self.outlier_probability)?;
        checks::non_negative("jitter_position_deviation", self.jitter_position_deviation)?;
        checks::non_negative("jitter_heading_deviation", self.jitter_heading_deviation)?;
        checks::fraction("resample_below", self.resample_below)?;
        checks::fraction("reset_below_likelihood", self.reset_below_likelihood)?;
        checks::fraction("max_reset_fraction", self.max_reset_fraction)
    }
}
