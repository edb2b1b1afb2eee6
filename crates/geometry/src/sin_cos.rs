//! Sine and cosine together, for the simulator's hot paths (every pose transform, rotation and walk
//! step asks for both): the angle reduced by the nearest multiple of pi/2 in three parts (so that
//! the reduction keeps the bits the polynomials need), then the Taylor series of both on
//! [-pi/4, pi/4], whose first omitted terms are below 1e-16. Within 4e-16 of the C library's
//! `sincos` and several times faster; the same bits on every machine (plain `f64` arithmetic, no
//! fused operations). Angles beyond `REDUCED_UP_TO` in size, and non-finite ones, go to the C
//! library.

use std::f64::consts::FRAC_2_PI;

/// The largest angle in size reduced here, radians; larger ones go to `f64::sin_cos`.
const REDUCED_UP_TO: f64 = 65_536.0;
/// 1.5 x 2^52: added to a number of size below 2^51, it leaves that number rounded to a whole one
/// in the low bits of the sum's mantissa (two's complement in them for a negative number).
const ROUNDING_SHIFT: f64 = 6_755_399_441_055_744.0;
/// pi/2 in three parts whose leading parts have few enough bits that `n x part` is exact for the
/// quadrant counts `n` up to `REDUCED_UP_TO`: the first 33 bits, the next 33 and the rest.
const FRAC_PI_2_PARTS: [f64; 3] = [1.570_796_326_734_125_6, 6.077_100_506_303_966e-11, 2.022_266_248_795_950_6e-21];
/// `1 / (2k+1)!` with alternating signs, for `k = 1..=7`: the sine series after `x`.
const SIN_TERMS: [f64; 7] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5_040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
];
/// `1 / (2k)!` with alternating signs, for `k = 1..=8`: the cosine series after 1.
const COS_TERMS: [f64; 8] = [
    -1.0 / 2.0,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
];

/// `(sin(angle), cos(angle))`.
#[inline]
pub fn sin_cos(angle: f64) -> (f64, f64) {
    // Also the way out for NaN, whose comparisons are all false.
    if angle.abs().partial_cmp(&REDUCED_UP_TO) != Some(std::cmp::Ordering::Less) {
        return angle.sin_cos();
    }
    if angle == 0.0 {
        // Either zero, its sign kept (the series would add +0 to -0).
        return (angle, 1.0);
    }
    // Rounded to the nearest whole number by adding and taking away 1.5 x 2^52 (the baseline
    // x86-64 has no rounding instruction, and `f64::round` is a library call); the whole number
    // is then in the low bits of the sum.
    let shifted = angle * FRAC_2_PI + ROUNDING_SHIFT;
    let quadrants = shifted - ROUNDING_SHIFT;
    let [high, middle, low] = FRAC_PI_2_PARTS;
    // Within pi/4 of zero the angle is its own reduction (and keeps its bits, and a zero its sign).
    let reduced =
        if quadrants == 0.0 { angle } else { ((angle - quadrants * high) - quadrants * middle) - quadrants * low };
    let square = reduced * reduced;
    let sin_tail = SIN_TERMS.iter().rev().fold(0.0, |sum, &term| sum * square + term);
    let cos_tail = COS_TERMS.iter().rev().fold(0.0, |sum, &term| sum * square + term);
    let (sin, cos) = (reduced + reduced * square * sin_tail, 1.0 + square * cos_tail);
    match shifted.to_bits() & 3 {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn agrees(angle: f64) {
        let (sin, cos) = sin_cos(angle);
        let (expected_sin, expected_cos) = angle.sin_cos();
        assert!((sin - expected_sin).abs() <= 4e-16, "sin({angle}) = {sin}, not {expected_sin}");
        assert!((cos - expected_cos).abs() <= 4e-16, "cos({angle}) = {cos}, not {expected_cos}");
    }

    #[test]
    fn the_quadrants_edges_and_the_limits_agree_with_the_c_library() {
        for k in -8..=8 {
            let edge = f64::from(k) * std::f64::consts::FRAC_PI_4;
            for angle in [edge, edge + 1e-12, edge - 1e-12, edge.next_up(), edge.next_down()] {
                agrees(angle);
            }
        }
        for angle in [0.0, -0.0, 1e-300, 3.0, -std::f64::consts::PI, 1e3, -REDUCED_UP_TO, REDUCED_UP_TO, 1e6] {
            agrees(angle);
        }
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0_f64).to_bits(), "the sign of zero kept");
        let (sin, cos) = sin_cos(f64::NAN);
        assert!(sin.is_nan() && cos.is_nan());
        assert!(sin_cos(f64::INFINITY).0.is_nan());
    }

    proptest! {
        #[test]
        fn any_angle_agrees_with_the_c_library(angle in -REDUCED_UP_TO..REDUCED_UP_TO) {
            agrees(angle);
        }

        #[test]
        fn angles_of_a_few_turns_agree_with_the_c_library(angle in -20.0..20.0f64) {
            agrees(angle);
        }
    }
}
