//! Where a filter starts: a known pose with some uncertainty, or nowhere in particular on the field.

use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Gaussian2, Isometry2, Point2};
use nalgebra::Matrix2;

use crate::PoseEstimate;

/// The belief a filter starts from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// Anywhere on the carpet, facing anywhere.
    Unknown,
    /// Near a pose.
    Known {
        /// The pose.
        robot_to_field: Isometry2<Robot, FieldFrame>,
        /// Deviation of the position in every direction, metres.
        position_deviation: f64,
        /// Deviation of the heading, radians.
        heading_deviation: f64,
    },
}

impl Start {
    /// The Gaussian belief of this start: for an unknown start, the mean and covariance of the
    /// uniform distribution over the carpet (`length^2 / 12` along, `width^2 / 12` across) and over
    /// headings (`pi^2 / 3`).
    pub fn gaussian(&self, field: &Field) -> PoseEstimate {
        match *self {
            Start::Unknown => PoseEstimate {
                position: Gaussian2::new(
                    Point2::origin(),
                    Matrix2::new(field.carpet.length.powi(2) / 12.0, 0.0, 0.0, field.carpet.width.powi(2) / 12.0),
                ),
                heading: 0.0,
                heading_variance: std::f64::consts::PI.powi(2) / 3.0,
            },
            Start::Known { robot_to_field, position_deviation, heading_deviation } => PoseEstimate {
                position: Gaussian2::isotropic(robot_to_field.origin(), position_deviation),
                heading: robot_to_field.theta(),
                heading_variance: heading_deviation.powi(2),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unknown_start_spreads_over_the_carpet() {
        let field = Field::default();
        let belief = Start::Unknown.gaussian(&field);
        assert_eq!(belief.position.mean, Point2::origin());
        assert!((belief.position.covariance[(0, 0)].sqrt() - 4.4 / 12f64.sqrt()).abs() < 1e-12);
        let known = Start::Known {
            robot_to_field: Isometry2::new(1.0, -0.5, 2.0),
            position_deviation: 0.1,
            heading_deviation: 0.2,
        };
        let belief = known.gaussian(&field);
        assert_eq!((belief.position.mean, belief.heading), (Point2::new(1.0, -0.5), 2.0));
        assert!((belief.heading_variance - 0.04).abs() < 1e-15);
    }
}
