//! `atan2` for the IK's hot path: the Taylor series of `atan` around the nearest of 17 points
//! `i / 16`, within 1e-12 rad of `f64::atan2` with a single division (the C library's takes
//! several times longer).

use std::f64::consts::{FRAC_PI_2, PI};

/// Table steps per unit of the reduced argument in [0, 1].
const STEPS: f64 = 16.0;

/// `2^52`: added to a number in [0, 2^51), it rounds it to an integer in the low mantissa bits.
const ROUNDING_BIAS: f64 = 4_503_599_627_370_496.0;

/// The low mantissa bits that hold indices up to 16.
const INDEX_MASK: u64 = 0x1f;

/// For `c = i / 16`, the Taylor coefficients `atan^(k)(c) / k!` for `k = 0..8`; with
/// `|r - c| <= 1/32` the first omitted term is below 1e-13.
const ATAN_TAYLOR: [[f64; 8]; 17] = [
    [0.0, 1.0, 0.0, -0.3333333333333333, 0.0, 0.2, 0.0, -0.14285714285714285],
    [
        0.06241880999595735,
        0.9961089494163424,
        -0.06201456494420809,
        -0.3255965744411859,
        0.06129253735193423,
        0.18849239252123207,
        -0.060260921564058226,
        -0.1276821375691372,
    ],
    [
        0.12435499454676144,
        0.9846153846153847,
        -0.12118343195266272,
        -0.30326930663025337,
        0.11564771541612688,
        0.1563884710350047,
        -0.10799203289571502,
        -0.08720236389717112,
    ],
    [
        0.18534794999569476,
        0.9660377358490566,
        -0.17498042007831968,
        -0.268816880153863,
        0.1575558835513323,
        0.11015087145241903,
        -0.13472304594573925,
        -0.03417393045517549,
    ],
    [
        0.24497866312686414,
        0.9411764705882353,
        -0.22145328719723184,
        -0.2257955085148246,
        0.18390584403922366,
        0.05827291058184028,
        -0.1382440239390581,
        0.016587229433004756,
    ],
    [
        0.3028848683749714,
        0.9110320284697508,
        -0.2593685490305341,
        -0.17820434590567655,
        0.19424802770316565,
        0.00892683268721251,
        -0.12221319485042208,
        0.05383747901208601,
    ],
    [
        0.35877067027057225,
        0.8767123287671232,
        -0.2882341902796022,
        -0.12985893504225607,
        0.1903892568557327,
        -0.0318406076388699,
        -0.09383083087154977,
        0.07282245349402094,
    ],
    [
        0.4124104415973873,
        0.839344262295082,
        -0.308218220908358,
        -0.08392389965092525,
        0.17557753251680414,
        -0.06089436996927601,
        -0.06097797755826137,
        0.07489423672083212,
    ],
    [
        0.4636476090008061,
        0.8,
        -0.32,
        -0.042666666666666665,
        0.1536,
        -0.077824,
        -0.030037333333333333,
        0.06506788571428572,
    ],
    [
        0.5123894603107377,
        0.7596439169139466,
        -0.3245956202837042,
        -0.0074201438640521455,
        0.12804448210964214,
        -0.08415939044671554,
        -0.004910003678043107,
        0.04926176605657244,
    ],
    [
        0.5585993153435624,
        0.7191011235955056,
        -0.32319151622269915,
        0.02130401005812549,
        0.10184143725436903,
        -0.08242613450013075,
        0.012919561541074584,
        0.032383585072754476,
    ],
    [
        0.6022873461349642,
        0.6790450928381963,
        -0.3170077886989988,
        0.04362328866270283,
        0.07708341842577798,
        -0.07535073678326322,
        0.02373292496487472,
        0.017553999832043015,
    ],
    [
        0.6435011087932844,
        0.64,
        -0.3072,
        0.060074666666666665,
        0.05505024,
        -0.06534725632,
        0.028789702656,
        0.006183218989348572,
    ],
    [
        0.6823165548747481,
        0.6023529411764705,
        -0.294798615916955,
        0.07142752588370989,
        0.03635019943918296,
        -0.05427909258611277,
        0.029677611118976946,
        -0.0015455727202494489,
    ],
    [
        0.7188299996216245,
        0.5663716814159292,
        -0.28067977132116845,
        0.07853829252307452,
        0.021102089472027703,
        -0.04342139512902428,
        0.027896528565508123,
        -0.00613352813493513,
    ],
    [
        0.7531512809621944,
        0.5322245322245323,
        -0.2655590181577708,
        0.08225029603740795,
        0.009109038982802065,
        -0.033537456217758534,
        0.024657740472706573,
        -0.008341653876645086,
    ],
    [
        std::f64::consts::FRAC_PI_4,
        0.5,
        -0.25,
        0.08333333333333333,
        0.0,
        -0.025,
        0.020833333333333332,
        -0.008928571428571428,
    ],
];

/// The angle of `(x, y)` in (-pi, pi], like `y.atan2(x)`; zero and non-finite inputs go to
/// `f64::atan2` itself.
#[inline]
pub fn fast_atan2(y: f64, x: f64) -> f64 {
    let (abs_x, abs_y) = (x.abs(), y.abs());
    let larger = abs_x.max(abs_y);
    if !(abs_x.is_finite() && abs_y.is_finite() && larger > 0.0) {
        return y.atan2(x);
    }
    let ratio = abs_x.min(abs_y) / larger;
    // Adding 2^52 rounds ratio * 16 (in [0, 16]) to an integer held in the low mantissa bits,
    // which gives the table index and its centre without float-integer conversions.
    let rounded = ratio * STEPS + ROUNDING_BIAS;
    let index = ((rounded.to_bits() & INDEX_MASK) as usize).min(ATAN_TAYLOR.len() - 1);
    let offset = ratio - (rounded - ROUNDING_BIAS) / STEPS;
    let [a0, a1, a2, a3, a4, a5, a6, a7] = ATAN_TAYLOR[index];
    // Estrin's scheme: pairs, then pairs of pairs, for a short dependency chain.
    let offset2 = offset * offset;
    let low = (a0 + a1 * offset) + (a2 + a3 * offset) * offset2;
    let high = (a4 + a5 * offset) + (a6 + a7 * offset) * offset2;
    let mut angle = low + high * (offset2 * offset2);
    if abs_y > abs_x {
        angle = FRAC_PI_2 - angle;
    }
    if x < 0.0 {
        angle = PI - angle;
    }
    if y < 0.0 { -angle } else { angle }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn axes_match_the_library_and_minus_pi_becomes_pi() {
        for (y, x) in [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0), (0.0, 0.0), (1.0, f64::NAN)] {
            let (fast, library) = (fast_atan2(y, x), f64::atan2(y, x));
            assert!(fast == library || (fast.is_nan() && library.is_nan()), "({y}, {x}): {fast} vs {library}");
        }
        assert_eq!(fast_atan2(-0.0, -2.0), PI, "the design's angles lie in (-pi, pi]");
    }

    proptest! {
        #[test]
        fn agrees_with_the_library(angle in -3.2f64..3.2, radius in 1e-6f64..1e3) {
            let (y, x) = (radius * angle.sin(), radius * angle.cos());
            prop_assert!((fast_atan2(y, x) - y.atan2(x)).abs() < 1e-12);
        }
    }
}
