//! A one-dimensional Gaussian over an angle: the mean kept in (-pi, pi], differences taken the
//! short way round, so an update across the +-pi seam moves the mean the right way.

use crate::{angle_difference, normalize_angle};

/// A Gaussian over an angle, radians, with a variance in square radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngleGaussian {
    mean: f64,
    variance: f64,
}

impl AngleGaussian {
    /// A Gaussian with `mean` (normalised) and `variance`.
    pub fn new(mean: f64, variance: f64) -> Self {
        Self { mean: normalize_angle(mean), variance }
    }

    /// The most probable angle, in (-pi, pi].
    pub fn mean(&self) -> f64 {
        self.mean
    }

    /// The variance, square radians.
    pub fn variance(&self) -> f64 {
        self.variance
    }

    /// The standard deviation, radians.
    pub fn deviation(&self) -> f64 {
        self.variance.sqrt()
    }

    /// The posterior of a measurement `measured` with variance `measurement_variance`, in the
    /// one-dimensional Kalman form; a measurement with no finite positive variance changes nothing.
    pub fn fuse(&self, measured: f64, measurement_variance: f64) -> AngleGaussian {
        let total = self.variance + measurement_variance;
        if !(total.is_finite() && total > 0.0 && measured.is_finite()) {
            return *self;
        }
        let gain = self.variance / total;
        AngleGaussian::new(self.mean + gain * angle_difference(measured, self.mean), (1.0 - gain) * self.variance)
    }

    /// Turned by `turn` radians, with `added_variance` more uncertainty.
    pub fn turned(&self, turn: f64, added_variance: f64) -> AngleGaussian {
        AngleGaussian::new(self.mean + turn, self.variance + added_variance)
    }

    /// The squared distance of `angle` from the mean the short way round, in variances.
    pub fn mahalanobis_squared(&self, angle: f64) -> f64 {
        angle_difference(angle, self.mean).powi(2) / self.variance
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::PI;

    #[test]
    fn an_update_across_the_seam_goes_the_short_way() {
        let prior = AngleGaussian::new(PI - 0.1, 0.01);
        let posterior = prior.fuse(-PI + 0.1, 0.01);
        assert!((posterior.mean() - PI).abs() < 1e-12, "{}", posterior.mean());
        assert!((posterior.variance() - 0.005).abs() < 1e-12);
        assert_eq!(prior.fuse(0.0, f64::INFINITY), prior);
    }

    proptest! {
        #[test]
        fn the_mean_stays_in_range_and_the_variance_shrinks(
            mean in -10.0f64..10.0, variance in 1e-6f64..10.0, measured in -10.0f64..10.0, noise in 1e-6f64..10.0,
        ) {
            let posterior = AngleGaussian::new(mean, variance).fuse(measured, noise);
            prop_assert!(posterior.mean() > -PI && posterior.mean() <= PI);
            prop_assert!(posterior.variance() <= variance.min(noise) * (1.0 + 1e-12));
        }
    }
}
