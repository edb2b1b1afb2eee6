//! The head's scan while walking: the pan sweeps from side to side, one sweep high (markers and
//! goals, at the horizon) and the next low (the ball, near the feet), as the CMPack robots looked
//! around while they had nothing to track.

use crate::localization_eval::LocalizationEvalParameters;

/// Head tilt and pan at `time`, radians: a triangle wave of pan with the tilt alternating each sweep.
pub fn scanning_head(time: f64, parameters: &LocalizationEvalParameters) -> (f64, f64) {
    let sweeps = time / parameters.sweep_time;
    let sweep = sweeps.floor();
    let along = sweeps - sweep;
    let pan = if sweep as i64 % 2 == 0 { 1.0 - 2.0 * along } else { -1.0 + 2.0 * along };
    let tilt = if sweep as i64 % 4 < 2 { parameters.high_tilt } else { parameters.low_tilt };
    (tilt, pan * parameters.pan_amplitude)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pan_sweeps_side_to_side_and_the_tilt_alternates_each_round_trip() {
        let parameters = LocalizationEvalParameters::default();
        let sweep = parameters.sweep_time;
        assert_eq!(scanning_head(0.0, &parameters), (parameters.high_tilt, parameters.pan_amplitude));
        let (_, middle) = scanning_head(sweep / 2.0, &parameters);
        assert!(middle.abs() < 1e-9);
        let (_, right) = scanning_head(sweep * 0.999999, &parameters);
        assert!((right + parameters.pan_amplitude).abs() < 1e-4);
        assert_eq!(scanning_head(2.5 * sweep, &parameters).0, parameters.low_tilt);
        assert_eq!(scanning_head(4.5 * sweep, &parameters).0, parameters.high_tilt);
    }
}
