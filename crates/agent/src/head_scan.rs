//! The head's scan while the robot has nothing to track: the pan sweeps from side to side, two
//! sweeps level (markers and goals, at the horizon) and two low (the ball, near the feet), as the
//! CMPack robots looked around.

use cmpack_config::{InvalidField, checks};
use serde::{Deserialize, Serialize};

/// The scan's shape (radians, seconds).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HeadScan {
    /// The largest pan either side, radians.
    pub pan_amplitude: f64,
    /// The time of one sweep from one side to the other, seconds.
    pub sweep_time: f64,
    /// The head's tilt on the level sweeps, radians.
    pub high_tilt: f64,
    /// The head's tilt on the low sweeps, radians.
    pub low_tilt: f64,
}

impl Default for HeadScan {
    fn default() -> Self {
        Self { pan_amplitude: 1.4, sweep_time: 1.6, high_tilt: 0.05, low_tilt: -0.35 }
    }
}

impl HeadScan {
    /// The head's tilt and pan at `time`, radians: a triangle wave of pan, the tilt changing every two sweeps.
    pub fn at(&self, time: f64) -> (f64, f64) {
        let sweeps = time / self.sweep_time;
        let sweep = sweeps.floor();
        let along = sweeps - sweep;
        let pan = if sweep as i64 % 2 == 0 { 1.0 - 2.0 * along } else { -1.0 + 2.0 * along };
        let tilt = if sweep as i64 % 4 < 2 { self.high_tilt } else { self.low_tilt };
        (tilt, pan * self.pan_amplitude)
    }

    /// The sweep time positive and the amplitude zero or more; `field` prefixes the names.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        checks::positive(&format!("{field}.sweep_time"), self.sweep_time)?;
        checks::non_negative(&format!("{field}.pan_amplitude"), self.pan_amplitude)?;
        for (name, tilt) in [("high_tilt", self.high_tilt), ("low_tilt", self.low_tilt)] {
            if !tilt.is_finite() {
                return Err(InvalidField::new(format!("{field}.{name}"), format!("{tilt} must be finite")));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pan_sweeps_side_to_side_and_the_tilt_alternates_every_two_sweeps() {
        let scan = HeadScan::default();
        let sweep = scan.sweep_time;
        assert_eq!(scan.at(0.0), (scan.high_tilt, scan.pan_amplitude));
        assert!(scan.at(sweep / 2.0).1.abs() < 1e-9);
        assert!((scan.at(sweep * 0.999999).1 + scan.pan_amplitude).abs() < 1e-4);
        assert_eq!(scan.at(2.5 * sweep).0, scan.low_tilt);
        assert_eq!(scan.at(4.5 * sweep).0, scan.high_tilt);
        assert!(HeadScan { sweep_time: 0.0, ..scan }.validate("scan").is_err());
    }
}
