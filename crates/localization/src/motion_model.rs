//! How uncertain odometry is: the variance a step of motion adds to the position and the heading,
//! growing with the distance walked and the angle turned (the CMPack'02 report's process update:
//! means move by the odometry, covariances grow additively). Both filters use it.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use nalgebra::Matrix2;
use serde::{Deserialize, Serialize};

use crate::Odometry;

/// Variance added per unit of motion (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MotionModel {
    /// Position variance along the robot's +x per metre walked, square metres per metre.
    pub forward_variance_per_metre: f64,
    /// Position variance along the robot's +y per metre walked, square metres per metre.
    pub sideways_variance_per_metre: f64,
    /// Position variance (both axes) per radian turned, square metres per radian.
    pub position_variance_per_radian: f64,
    /// Heading variance per radian turned, square radians per radian.
    pub heading_variance_per_radian: f64,
    /// Heading variance per metre walked, square radians per metre.
    pub heading_variance_per_metre: f64,
}

impl Default for MotionModel {
    /// The shipped `config/localization/motion.toml`: the slip of the simulator's walk (10% of each
    /// component of the motion, drawn anew every 0.5 s) written as variance per unit of motion.
    fn default() -> Self {
        Self {
            forward_variance_per_metre: 0.001,
            sideways_variance_per_metre: 0.001,
            position_variance_per_radian: 0.0002,
            heading_variance_per_radian: 0.01,
            heading_variance_per_metre: 0.002,
        }
    }
}

/// What one step of motion adds: position covariance in the robot frame at the step's start, and heading variance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionNoise {
    /// Position covariance in the robot frame, square metres.
    pub position_covariance_in_robot: Matrix2<f64>,
    /// Heading variance, square radians.
    pub heading_variance: f64,
}

impl MotionModel {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Every variance rate must be zero or more.
    pub fn validate(&self) -> Result<(), InvalidField> {
        for (field, value) in [
            ("forward_variance_per_metre", self.forward_variance_per_metre),
            ("sideways_variance_per_metre", self.sideways_variance_per_metre),
            ("position_variance_per_radian", self.position_variance_per_radian),
            ("heading_variance_per_radian", self.heading_variance_per_radian),
            ("heading_variance_per_metre", self.heading_variance_per_metre),
        ] {
            checks::non_negative(field, value)?;
        }
        Ok(())
    }

    /// The uncertainty one step of `odometry` adds.
    pub fn noise(&self, odometry: &Odometry) -> MotionNoise {
        let distance = odometry.x().hypot(odometry.y());
        let turn = odometry.theta().abs();
        let shared = self.position_variance_per_radian * turn;
        MotionNoise {
            position_covariance_in_robot: Matrix2::new(
                self.forward_variance_per_metre * distance + shared,
                0.0,
                0.0,
                self.sideways_variance_per_metre * distance + shared,
            ),
            heading_variance: self.heading_variance_per_radian * turn + self.heading_variance_per_metre * distance,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standing_still_adds_nothing_and_motion_adds_in_proportion() {
        let model = MotionModel::default();
        let still = model.noise(&Odometry::identity());
        assert_eq!(still.position_covariance_in_robot, Matrix2::zeros());
        assert_eq!(still.heading_variance, 0.0);
        let one = model.noise(&Odometry::new(0.1, 0.0, 0.0));
        let two = model.noise(&Odometry::new(0.2, 0.0, 0.0));
        assert!(
            (two.position_covariance_in_robot[(0, 0)] - 2.0 * one.position_covariance_in_robot[(0, 0)]).abs() < 1e-15
        );
        assert!(model.noise(&Odometry::new(0.0, 0.0, -0.3)).heading_variance > 0.0);
        let bad = MotionModel { heading_variance_per_metre: -1.0, ..model };
        assert_eq!(bad.validate().unwrap_err().field, "heading_variance_per_metre");
    }
}
