//! A two-dimensional Gaussian over points of one frame, full covariance, and the product of two
//! such Gaussians in Kalman form (the Bayesian update of a position by a position-like measurement).

use std::fmt;

use nalgebra::{Matrix2, Vector2 as RawVector2};

use crate::frames::Frame;
use crate::{Point2, Vector2};

/// A Gaussian over points of frame `F`: a mean and a symmetric positive-definite covariance, square metres.
#[derive(Clone, Copy, PartialEq)]
pub struct Gaussian2<F> {
    /// The most probable point.
    pub mean: Point2<F>,
    /// The covariance, in `F`'s axes.
    pub covariance: Matrix2<f64>,
}

/// The two axes of a Gaussian's ellipse: the deviations along the major and minor axes and the
/// direction of the major axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EllipseAxes {
    /// Standard deviation along the major axis, metres.
    pub major_deviation: f64,
    /// Standard deviation along the minor axis, metres.
    pub minor_deviation: f64,
    /// Direction of the major axis, radians counter-clockwise from `F`'s +x, in (-pi/2, pi/2].
    pub major_angle: f64,
}

impl<F> Gaussian2<F> {
    /// A Gaussian with this mean and covariance.
    pub fn new(mean: Point2<F>, covariance: Matrix2<f64>) -> Self {
        Self { mean, covariance }
    }

    /// A Gaussian whose ellipse has deviation `along` in the direction `angle` (radians from +x) and
    /// `across` perpendicular to it.
    pub fn with_axes(mean: Point2<F>, angle: f64, along: f64, across: f64) -> Self {
        let (sin, cos) = angle.sin_cos();
        let rotation = Matrix2::new(cos, -sin, sin, cos);
        let axes = Matrix2::new(along * along, 0.0, 0.0, across * across);
        Self { mean, covariance: symmetric(rotation * axes * rotation.transpose()) }
    }

    /// A round Gaussian with the same deviation in every direction.
    pub fn isotropic(mean: Point2<F>, deviation: f64) -> Self {
        Self { mean, covariance: Matrix2::identity() * (deviation * deviation) }
    }

    /// The product of this Gaussian (the prior) and `measurement`, renormalised: the posterior of
    /// the Bayesian update, computed as the Kalman filter does (`K = P (P + R)^-1`). `None` when
    /// `P + R` is singular.
    pub fn fuse(&self, measurement: &Gaussian2<F>) -> Option<Gaussian2<F>> {
        let gain = self.covariance * (self.covariance + measurement.covariance).try_inverse()?;
        let innovation: RawVector2<f64> = measurement.mean.inner - self.mean.inner;
        let mean = Point2::wrap(self.mean.inner + gain * innovation);
        let covariance = (Matrix2::identity() - gain) * self.covariance;
        Some(Gaussian2 { mean, covariance: symmetric(covariance) })
    }

    /// The squared Mahalanobis distance of `point` from the mean (in standard deviations, squared).
    pub fn mahalanobis_squared(&self, point: &Point2<F>) -> f64 {
        let offset = point.inner - self.mean.inner;
        self.covariance.try_inverse().map_or(f64::INFINITY, |information| offset.dot(&(information * offset)))
    }

    /// The variance of the projection onto the unit direction `direction`.
    pub fn variance_along(&self, direction: &Vector2<F>) -> f64 {
        direction.inner.dot(&(self.covariance * direction.inner))
    }

    /// The axes of the one-standard-deviation ellipse.
    pub fn ellipse_axes(&self) -> EllipseAxes {
        let (a, b, c) = (self.covariance[(0, 0)], self.covariance[(0, 1)], self.covariance[(1, 1)]);
        let middle = (a + c) / 2.0;
        let radius = (((a - c) / 2.0).powi(2) + b * b).sqrt();
        let major_angle = 0.5 * (2.0 * b).atan2(a - c);
        EllipseAxes {
            major_deviation: (middle + radius).max(0.0).sqrt(),
            minor_deviation: (middle - radius).max(0.0).sqrt(),
            major_angle: if major_angle <= -std::f64::consts::FRAC_PI_2 {
                major_angle + std::f64::consts::PI
            } else {
                major_angle
            },
        }
    }

    /// The same Gaussian with no deviation below `floor` in any direction: the covariance's
    /// eigenvalues raised to at least `floor^2`, its axes kept.
    pub fn with_min_deviation(&self, floor: f64) -> Gaussian2<F> {
        let axes = self.ellipse_axes();
        if axes.minor_deviation >= floor {
            return Gaussian2 { mean: self.mean, covariance: self.covariance };
        }
        let major = axes.major_deviation.max(floor);
        Gaussian2::with_axes(self.mean, axes.major_angle, major, floor)
    }

    /// True when the mean and every covariance entry are finite.
    pub fn is_finite(&self) -> bool {
        self.mean.x.is_finite() && self.mean.y.is_finite() && self.covariance.iter().all(|value| value.is_finite())
    }
}

impl<F: Frame> fmt::Debug for Gaussian2<F> {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.debug_struct("Gaussian2").field("mean", &self.mean).field("covariance", &self.covariance).finish()
    }
}

/// The symmetric part of `matrix`, which rounding in the update would otherwise let drift.
fn symmetric(matrix: Matrix2<f64>) -> Matrix2<f64> {
    (matrix + matrix.transpose()) * 0.5
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::Field;
    use proptest::prelude::*;

    #[test]
    fn fusing_equal_round_gaussians_meets_halfway_and_halves_the_variance() {
        let prior = Gaussian2::<Field>::isotropic(Point2::new(0.0, 0.0), 1.0);
        let measurement = Gaussian2::isotropic(Point2::new(2.0, 0.0), 1.0);
        let posterior = prior.fuse(&measurement).unwrap();
        assert!(posterior.mean.distance(&Point2::new(1.0, 0.0)) < 1e-12);
        assert!((posterior.covariance - Matrix2::identity() * 0.5).norm() < 1e-12);
    }

    #[test]
    fn a_long_thin_measurement_informs_only_across() {
        let prior = Gaussian2::<Field>::isotropic(Point2::new(0.0, 0.0), 1.0);
        let line_along_x = Gaussian2::with_axes(Point2::new(5.0, 1.0), 0.0, 1e3, 0.1);
        let posterior = prior.fuse(&line_along_x).unwrap();
        assert!(posterior.mean.x.abs() < 1e-4 && (posterior.mean.y - 1.0).abs() < 0.02, "{:?}", posterior.mean);
        let axes = posterior.ellipse_axes();
        assert!((axes.major_deviation - 1.0).abs() < 1e-3 && axes.minor_deviation < 0.1, "{axes:?}");
        assert!(axes.major_angle.abs() < 1e-6);
    }

    #[test]
    fn ellipse_axes_recover_the_axes_a_gaussian_was_made_with() {
        let gaussian = Gaussian2::<Field>::with_axes(Point2::origin(), 1.0, 0.5, 0.2);
        let axes = gaussian.ellipse_axes();
        assert!((axes.major_deviation - 0.5).abs() < 1e-12 && (axes.minor_deviation - 0.2).abs() < 1e-12);
        assert!((axes.major_angle - 1.0).abs() < 1e-12);
        assert!((gaussian.mahalanobis_squared(&Point2::new(0.5 * 1f64.cos(), 0.5 * 1f64.sin())) - 1.0).abs() < 1e-9);
        let direction = Vector2::new(1f64.cos(), 1f64.sin());
        assert!((gaussian.variance_along(&direction) - 0.25).abs() < 1e-12);
    }

    #[test]
    fn a_floor_raises_only_the_narrow_axes() {
        let thin = Gaussian2::<Field>::with_axes(Point2::new(1.0, 2.0), 0.4, 0.5, 0.01);
        let floored = thin.with_min_deviation(0.05).ellipse_axes();
        assert!((floored.major_deviation - 0.5).abs() < 1e-12 && (floored.minor_deviation - 0.05).abs() < 1e-12);
        assert!((floored.major_angle - 0.4).abs() < 1e-12);
        let tiny = Gaussian2::<Field>::isotropic(Point2::origin(), 0.001).with_min_deviation(0.05).ellipse_axes();
        assert!((tiny.major_deviation - 0.05).abs() < 1e-12 && (tiny.minor_deviation - 0.05).abs() < 1e-12);
        assert_eq!(thin.with_min_deviation(0.001), thin);
    }

    proptest! {
        #[test]
        fn fusing_never_grows_the_variance_in_any_direction(
            angle_a in -3.2f64..3.2, along_a in 0.01f64..3.0, across_a in 0.01f64..3.0,
            angle_b in -3.2f64..3.2, along_b in 0.01f64..30.0, across_b in 0.001f64..3.0,
            x in -3.0f64..3.0, y in -3.0f64..3.0, direction in -3.2f64..3.2,
        ) {
            let prior = Gaussian2::<Field>::with_axes(Point2::origin(), angle_a, along_a, across_a);
            let measurement = Gaussian2::with_axes(Point2::new(x, y), angle_b, along_b, across_b);
            prop_assert_eq!(measurement.covariance, measurement.covariance.transpose());
            let posterior = prior.fuse(&measurement).unwrap();
            prop_assert!(posterior.is_finite());
            let unit = Vector2::new(direction.cos(), direction.sin());
            prop_assert!(posterior.variance_along(&unit) <= prior.variance_along(&unit) * (1.0 + 1e-9));
            prop_assert!(posterior.variance_along(&unit) <= measurement.variance_along(&unit) * (1.0 + 1e-9));
        }
    }
}
