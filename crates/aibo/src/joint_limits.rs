//! A joint's allowed range, in radians.

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The closed range `[min, max]` a joint may take, radians.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointLimit {
    /// Smallest allowed angle, radians.
    pub min: f64,
    /// Largest allowed angle, radians.
    pub max: f64,
}

/// An angle outside a joint's limits.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{joint} = {angle:.4} rad ({degrees:.1} deg) is outside its limits [{min:.4}, {max:.4}] rad")]
pub struct JointLimitError {
    /// Which joint.
    pub joint: String,
    /// The offending angle, radians.
    pub angle: f64,
    /// The same in degrees, for people.
    pub degrees: f64,
    /// Lower limit, radians.
    pub min: f64,
    /// Upper limit, radians.
    pub max: f64,
}

impl JointLimit {
    /// A range given in degrees, as the design's tables quote them.
    pub fn from_degrees(min_degrees: f64, max_degrees: f64) -> Self {
        Self { min: min_degrees.to_radians(), max: max_degrees.to_radians() }
    }

    /// True when `angle` lies in the closed range.
    pub fn contains(&self, angle: f64) -> bool {
        (self.min..=self.max).contains(&angle)
    }

    /// The allowed angle nearest `angle` (the middle of the range for a NaN).
    pub fn clamp(&self, angle: f64) -> f64 {
        if angle.is_nan() { (self.min + self.max) / 2.0 } else { angle.clamp(self.min, self.max) }
    }

    /// `Ok(angle)` when allowed, else an error naming `joint`.
    pub fn check(&self, joint: &str, angle: f64) -> Result<f64, JointLimitError> {
        if self.contains(angle) {
            Ok(angle)
        } else {
            Err(JointLimitError {
                joint: joint.to_owned(),
                angle,
                degrees: angle.to_degrees(),
                min: self.min,
                max: self.max,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn check_names_the_joint_and_the_limits() {
        let tilt = JointLimit::from_degrees(-82.0, 43.0);
        assert!(tilt.check("head tilt", 0.5).is_ok());
        let error = tilt.check("head tilt", 1.0).unwrap_err().to_string();
        assert!(error.contains("head tilt") && error.contains("57.3 deg"), "{error}");
        assert!(!tilt.contains(f64::NAN));
        assert_eq!(tilt.clamp(1.0), tilt.max);
        assert!(tilt.contains(tilt.clamp(f64::NAN)));
    }
}
