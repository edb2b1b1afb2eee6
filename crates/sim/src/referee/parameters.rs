//! The referee's constants, with defaults; `config/sim/referee.toml` writes them out.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use serde::{Deserialize, Serialize};

/// The rules' numbers (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RefereeParameters {
    /// Playing time of a half, seconds (10 min).
    pub half_duration: f64,
    /// Time in the ready state before the robots are placed, seconds.
    pub ready_duration: f64,
    /// Time in the set state, placed, before the kick-off, seconds.
    pub set_duration: f64,
    /// A robot may hold the ball this long, seconds.
    pub holding_limit: f64,
    /// A ball that has moved less than `stuck_ball_distance` for this long is put back in play, seconds.
    pub stuck_ball_time: f64,
    /// See `stuck_ball_time`, metres.
    pub stuck_ball_distance: f64,
    /// A penalised robot is out for this long, seconds.
    pub penalty_duration: f64,
}

impl Default for RefereeParameters {
    fn default() -> Self {
        Self {
            half_duration: 600.0,
            ready_duration: 2.0,
            set_duration: 1.0,
            holding_limit: 3.0,
            stuck_ball_time: 10.0,
            stuck_ball_distance: 0.05,
            penalty_duration: 30.0,
        }
    }
}

impl RefereeParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Every time and distance positive (the ready and set times may be zero).
    pub fn validate(&self) -> Result<(), InvalidField> {
        for (field, value) in [
            ("half_duration", self.half_duration),
            ("holding_limit", self.holding_limit),
            ("stuck_ball_time", self.stuck_ball_time),
            ("stuck_ball_distance", self.stuck_ball_distance),
            ("penalty_duration", self.penalty_duration),
        ] {
            checks::positive(field, value)?;
        }
        checks::non_negative("ready_duration", self.ready_duration)?;
        checks::non_negative("set_duration", self.set_duration)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_holds_the_defaults() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/sim/referee.toml");
        assert_eq!(RefereeParameters::from_toml_file(&path).unwrap(), RefereeParameters::default());
        let endless = RefereeParameters { half_duration: 0.0, ..RefereeParameters::default() };
        assert_eq!(endless.validate().unwrap_err().field, "half_duration");
    }
}
