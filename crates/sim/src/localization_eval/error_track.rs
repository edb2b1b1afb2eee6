//! Scoring one filter over one run: its error at every camera frame, how long it took to find the
//! robot after the start and after each kidnap, and its errors while walking (leaving out a settle
//! time after each of those).

use serde::Serialize;

use crate::localization_eval::LocalizationEvalParameters;

/// One camera frame's error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameError {
    /// Time, seconds.
    pub time: f64,
    /// Distance of the estimate from the truth, metres.
    pub position: f64,
    /// Heading error, radians, absolute.
    pub heading: f64,
}

/// The scores of one filter over one run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FilterScores {
    /// Mean position error while walking, metres.
    pub position_error_mean_m: f64,
    /// 90th percentile of the position error while walking, metres.
    pub position_error_p90_m: f64,
    /// Mean heading error while walking, degrees.
    pub heading_error_mean_deg: f64,
    /// 90th percentile of the heading error while walking, degrees.
    pub heading_error_p90_deg: f64,
    /// Time to converge from the start, seconds (`null`: it never did before the first kidnap).
    pub converge_s: Option<f64>,
    /// Time to recover after each kidnap, seconds (`null`: not before the next one or the end).
    pub kidnap_recovery_s: Vec<Option<f64>>,
    /// Mean time of one sensor update (a frame with landmarks), microseconds.
    pub update_us: f64,
    /// Mean time of one odometry update (an 8 ms motion frame), microseconds.
    pub motion_update_us: f64,
}

/// The errors of one filter, frame by frame, with the times the robot was put somewhere new.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ErrorTrack {
    /// Every camera frame's error, in time order.
    pub frames: Vec<FrameError>,
    /// When each segment starts: 0, then each kidnap's time.
    pub segment_starts: Vec<f64>,
}

impl ErrorTrack {
    /// The first time after `start` (and before `end`) from which the error stays within the
    /// converged bounds for the hold time, as time since `start`.
    fn settled_after(&self, start: f64, end: f64, parameters: &LocalizationEvalParameters) -> Option<f64> {
        let frames: Vec<&FrameError> =
            self.frames.iter().filter(|frame| frame.time >= start && frame.time < end).collect();
        let within = |frame: &FrameError| {
            frame.position <= parameters.converged_position && frame.heading <= parameters.converged_heading
        };
        let last_time = frames.last()?.time;
        for (index, frame) in frames.iter().enumerate() {
            if frame.time + parameters.converged_hold > last_time + 1e-9 {
                return None;
            }
            let holds = frames[index..]
                .iter()
                .take_while(|later| later.time <= frame.time + parameters.converged_hold + 1e-9)
                .all(|later| within(later));
            if holds {
                return Some(to_milliseconds(frame.time - start));
            }
        }
        None
    }

    /// The position (metres) and heading (radians) errors of the frames while walking: those at
    /// least `settle_time` after the start and after each kidnap.
    pub fn walking_errors(&self, settle_time: f64) -> Vec<(f64, f64)> {
        self.frames
            .iter()
            .filter(|frame| {
                let start =
                    self.segment_starts.iter().rev().find(|&&start| start <= frame.time).copied().unwrap_or(0.0);
                frame.time >= start + settle_time
            })
            .map(|frame| (frame.position, frame.heading))
            .collect()
    }

    /// The scores, with the measured update costs.
    pub fn scores(
        &self,
        parameters: &LocalizationEvalParameters,
        update_us: f64,
        motion_update_us: f64,
    ) -> FilterScores {
        let ends: Vec<f64> = self.segment_starts.iter().skip(1).copied().chain([f64::INFINITY]).collect();
        let settles: Vec<Option<f64>> = self
            .segment_starts
            .iter()
            .zip(&ends)
            .map(|(&start, &end)| self.settled_after(start, end, parameters))
            .collect();
        let walking = self.walking_errors(parameters.settle_time);
        let positions: Vec<f64> = walking.iter().map(|error| error.0).collect();
        let headings: Vec<f64> = walking.iter().map(|error| error.1.to_degrees()).collect();
        FilterScores {
            position_error_mean_m: mean(&positions),
            position_error_p90_m: percentile(&positions, 0.9),
            heading_error_mean_deg: mean(&headings),
            heading_error_p90_deg: percentile(&headings, 0.9),
            converge_s: settles.first().copied().flatten(),
            kidnap_recovery_s: settles.into_iter().skip(1).collect(),
            update_us,
            motion_update_us,
        }
    }
}

/// `seconds` rounded to the millisecond: times come from counting 8 ms frames in floating point.
pub fn to_milliseconds(seconds: f64) -> f64 {
    (seconds * 1000.0).round() / 1000.0
}

/// The mean, NaN for no values.
pub fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

/// The `fraction` quantile by the nearest rank, NaN for no values.
pub fn percentile(values: &[f64], fraction: f64) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    if sorted.is_empty() {
        return f64::NAN;
    }
    let rank = ((fraction * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted[rank - 1]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn track(errors: impl Fn(f64) -> (f64, f64), kidnaps: &[f64]) -> ErrorTrack {
        let frames = (0..1500)
            .map(|index| {
                let time = f64::from(index) * 0.04;
                let (position, heading) = errors(time);
                FrameError { time, position, heading }
            })
            .collect();
        ErrorTrack { frames, segment_starts: [0.0].iter().chain(kidnaps).copied().collect() }
    }

    #[test]
    fn convergence_and_recovery_are_the_first_times_the_error_stays_small() {
        let parameters = LocalizationEvalParameters::default();
        let errors = |time: f64| {
            let since = if time >= 40.0 {
                time - 40.0
            } else if time >= 20.0 {
                time - 20.0
            } else {
                time
            };
            let lost = if time >= 40.0 { true } else { since < if time >= 20.0 { 2.0 } else { 3.0 } };
            if lost { (1.0, 0.5) } else { (0.05, 0.02) }
        };
        let scores = track(errors, &[20.0, 40.0]).scores(&parameters, 1.0, 0.1);
        assert!((scores.converge_s.unwrap() - 3.0).abs() < 0.05, "{scores:?}");
        assert!((scores.kidnap_recovery_s[0].unwrap() - 2.0).abs() < 0.05);
        assert_eq!(scores.kidnap_recovery_s[1], None);
        assert!(scores.position_error_p90_m == 1.0 && scores.position_error_mean_m > 0.05);
    }

    #[test]
    fn a_brief_lapse_inside_the_hold_delays_convergence_and_errors_skip_the_settle_time() {
        let parameters = LocalizationEvalParameters::default();
        let errors = |time: f64| if time < 1.0 || (1.5..1.6).contains(&time) { (0.5, 0.0) } else { (0.1, 0.0) };
        let scores = track(errors, &[]).scores(&parameters, 1.0, 0.1);
        assert!((scores.converge_s.unwrap() - 1.6).abs() < 0.05, "{scores:?}");
        assert!((scores.position_error_mean_m - 0.1).abs() < 1e-12, "the lapse is inside the settle time");
        assert_eq!(percentile(&[3.0, 1.0, 2.0], 0.5), 2.0);
    }
}
