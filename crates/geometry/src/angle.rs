//! Angles in radians, normalised to (-pi, pi].

use std::f64::consts::{PI, TAU};

/// Wraps an angle in radians into (-pi, pi]; an angle already there comes back unchanged.
pub fn normalize_angle(angle: f64) -> f64 {
    if angle > -PI && angle <= PI {
        return angle;
    }
    let wrapped = angle.rem_euclid(TAU);
    if wrapped > PI { wrapped - TAU } else { wrapped }
}

/// The signed smallest rotation from `from` to `to`, in (-pi, pi].
pub fn angle_difference(to: f64, from: f64) -> f64 {
    normalize_angle(to - from)
}

/// Converts degrees (as the CMPack'02 report quotes them) to radians.
pub fn degrees(value_in_degrees: f64) -> f64 {
    value_in_degrees.to_radians()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    #[test]
    fn pi_stays_pi_and_minus_pi_becomes_pi() {
        assert_relative_eq!(normalize_angle(PI), PI);
        assert_relative_eq!(normalize_angle(-PI), PI);
        assert_relative_eq!(normalize_angle(3.0 * PI / 2.0), -PI / 2.0, epsilon = 1e-12);
        assert_eq!(normalize_angle(-0.3), -0.3);
    }

    #[test]
    fn difference_takes_the_short_way_round() {
        assert_relative_eq!(angle_difference(degrees(-170.0), degrees(170.0)), degrees(20.0), epsilon = 1e-12);
    }

    proptest! {
        #[test]
        fn normalised_angles_are_in_range_and_equivalent(angle in -100.0f64..100.0) {
            let normalised = normalize_angle(angle);
            prop_assert!(normalised > -PI && normalised <= PI);
            prop_assert!((normalised.sin() - angle.sin()).abs() < 1e-9);
            prop_assert!((normalised.cos() - angle.cos()).abs() < 1e-9);
        }
    }
}
