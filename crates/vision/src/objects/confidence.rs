//! The shapes the filters' confidences take: a Gaussian fall-off around an ideal value and a clamped ramp.

/// `exp(-x^2 / (2 sigma^2))`: 1 at the ideal (`x = 0`), falling off smoothly; 0 for a non-positive `sigma` unless `x = 0`.
pub fn gaussian_falloff(x: f64, sigma: f64) -> f64 {
    if x == 0.0 {
        return 1.0;
    }
    if sigma <= 0.0 {
        return 0.0;
    }
    (-(x * x) / (2.0 * sigma * sigma)).exp()
}

/// 1 at or below `start`, 0 at or above `end`, linear between (`start < end`); a step at `start` otherwise.
pub fn falling_ramp(x: f64, start: f64, end: f64) -> f64 {
    if end <= start {
        return if x <= start { 1.0 } else { 0.0 };
    }
    ((end - x) / (end - start)).clamp(0.0, 1.0)
}

/// How well two positive estimates of one distance agree: a fall-off of their difference over the larger.
pub fn agreement_confidence(first: f64, second: f64, sigma: f64) -> f64 {
    let scale = first.max(second);
    if scale <= 0.0 {
        return 1.0;
    }
    gaussian_falloff((first - second) / scale, sigma)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_falloff_is_one_at_the_ideal_and_about_0_61_one_sigma_away() {
        assert_eq!(gaussian_falloff(0.0, 0.2), 1.0);
        assert!((gaussian_falloff(0.2, 0.2) - (-0.5f64).exp()).abs() < 1e-12);
        assert_eq!(gaussian_falloff(0.1, 0.0), 0.0);
    }

    #[test]
    fn the_ramp_falls_from_one_to_zero_between_its_ends() {
        assert_eq!(falling_ramp(0.1, 0.2, 0.6), 1.0);
        assert!((falling_ramp(0.4, 0.2, 0.6) - 0.5).abs() < 1e-12);
        assert_eq!(falling_ramp(0.7, 0.2, 0.6), 0.0);
        assert_eq!(falling_ramp(0.3, 0.3, 0.3), 1.0);
    }
}
