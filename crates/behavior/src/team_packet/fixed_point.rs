//! Real values as whole numbers of a step, and a covariance as two deviations and a correlation,
//! the form in which any value the bytes can hold decodes to a positive semi-definite matrix.

use cmpack_geometry::nalgebra::Matrix2;

/// `value` in whole `step`s, rounded to the nearest; beyond i16 it saturates, and NaN gives 0.
pub(super) fn signed_steps(value: f64, step: f64) -> i16 {
    (value / step).round() as i16
}

/// `value` in whole `step`s, rounded to the nearest; below 0 it gives 0, beyond u16 it saturates,
/// and NaN (a deviation or age nothing is known of) gives the largest.
pub(super) fn unsigned_steps(value: f64, step: f64) -> u16 {
    if value.is_nan() { u16::MAX } else { (value / step).round() as u16 }
}

/// `value` in whole `step`s, rounded to the nearest; below 0 and NaN give 0, beyond u32 it saturates.
pub(super) fn long_steps(value: f64, step: f64) -> u32 {
    (value / step).round() as u32
}

/// A 2x2 covariance as the deviations along the two axes and their correlation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Spread {
    /// Deviation along x.
    pub x_deviation: f64,
    /// Deviation along y.
    pub y_deviation: f64,
    /// Correlation coefficient, in [-1, 1].
    pub correlation: f64,
}

impl Spread {
    /// The spread of `covariance` (its symmetric part); a negative variance gives a NaN deviation,
    /// and a correlation beyond what the variances allow is clamped to [-1, 1].
    pub fn of(covariance: &Matrix2<f64>) -> Self {
        let x_deviation = covariance[(0, 0)].sqrt();
        let y_deviation = covariance[(1, 1)].sqrt();
        let covariance_xy = (covariance[(0, 1)] + covariance[(1, 0)]) / 2.0;
        let deviations = x_deviation * y_deviation;
        let correlation = if deviations > 0.0 { (covariance_xy / deviations).clamp(-1.0, 1.0) } else { 0.0 };
        Self { x_deviation, y_deviation, correlation }
    }

    /// The covariance; positive semi-definite whenever the correlation is in [-1, 1].
    pub fn covariance(&self) -> Matrix2<f64> {
        let covariance_xy = self.correlation * self.x_deviation * self.y_deviation;
        Matrix2::new(self.x_deviation.powi(2), covariance_xy, covariance_xy, self.y_deviation.powi(2))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_round_to_the_nearest_and_saturate() {
        assert_eq!(signed_steps(1.2344, 0.001), 1234);
        assert_eq!(signed_steps(-1.2346, 0.001), -1235);
        assert_eq!(signed_steps(40.0, 0.001), i16::MAX);
        assert_eq!(signed_steps(f64::NAN, 0.001), 0);
        assert_eq!(unsigned_steps(-0.3, 0.001), 0);
        assert_eq!(unsigned_steps(f64::INFINITY, 0.001), u16::MAX);
        assert_eq!(unsigned_steps(f64::NAN, 0.001), u16::MAX);
        assert_eq!(long_steps(f64::NAN, 0.001), 0);
        assert_eq!(long_steps(12.0006, 0.001), 12_001);
    }

    #[test]
    fn a_spread_gives_back_the_covariance_it_was_taken_from() {
        let covariance = Matrix2::new(0.04, -0.006, -0.006, 0.01);
        let spread = Spread::of(&covariance);
        assert!((spread.x_deviation - 0.2).abs() < 1e-12 && (spread.y_deviation - 0.1).abs() < 1e-12);
        assert!((spread.correlation + 0.3).abs() < 1e-12);
        assert!((spread.covariance() - covariance).norm() < 1e-15);
    }

    #[test]
    fn a_covariance_that_is_not_positive_semi_definite_is_clamped_to_one_that_is() {
        let spread = Spread::of(&Matrix2::new(0.01, 0.5, 0.5, 0.01));
        assert_eq!(spread.correlation, 1.0);
        assert!(spread.covariance().determinant() >= -1e-18);
        assert_eq!(Spread::of(&Matrix2::new(0.0, 0.0, 0.0, 0.04)).correlation, 0.0);
        assert!(Spread::of(&Matrix2::new(-1.0, 0.0, 0.0, 0.04)).x_deviation.is_nan());
    }
}
