//! What the vision evaluation counts for one kind of object: how many could have been found and were,
//! how many reports were false, the distance and bearing errors, and (for markers) identities.

use serde::Serialize;

use crate::localization_eval;

/// The value below which `fraction` of `values` lie (nearest rank); `None` if there are none.
fn percentile(values: &[f64], fraction: f64) -> Option<f64> {
    (!values.is_empty()).then(|| localization_eval::percentile(values, fraction))
}

/// The counts and errors of one kind of object over all frames.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tally {
    /// Truth objects (or frames) where the object should be found.
    pub eligible: u32,
    /// Of those, how many were found.
    pub detected: u32,
    /// Chances for a false report (frames without the object, or reports made, as the kind defines).
    pub negatives: u32,
    /// False reports.
    pub false_positives: u32,
    /// Relative distance errors, |found - true| / true.
    pub distance_errors: Vec<f64>,
    /// Absolute bearing errors, radians.
    pub bearing_errors: Vec<f64>,
    /// Detections whose identity was checked.
    pub identities_checked: u32,
    /// Of those, how many were right.
    pub identities_right: u32,
}

impl Tally {
    /// Records the errors of a found object against the truth (ground distance and bearing from the robot origin).
    pub fn add_errors(
        &mut self,
        (found_distance, found_bearing): (f64, f64),
        (true_distance, true_bearing): (f64, f64),
    ) {
        if true_distance > 0.0 {
            self.distance_errors.push((found_distance - true_distance).abs() / true_distance);
        }
        self.bearing_errors.push(cmpack_geometry::angle_difference(found_bearing, true_bearing).abs());
    }

    /// The summary for the report.
    pub fn summary(&self) -> TallySummary {
        let rate = |part: u32, whole: u32| (whole > 0).then(|| f64::from(part) / f64::from(whole));
        let degrees = |value: Option<f64>| value.map(f64::to_degrees);
        TallySummary {
            eligible: self.eligible,
            detected: self.detected,
            detection_rate: rate(self.detected, self.eligible),
            negatives: self.negatives,
            false_positives: self.false_positives,
            false_positive_rate: rate(self.false_positives, self.negatives),
            errors_measured: self.bearing_errors.len(),
            distance_error_median: percentile(&self.distance_errors, 0.5),
            distance_error_p90: percentile(&self.distance_errors, 0.9),
            bearing_error_median_deg: degrees(percentile(&self.bearing_errors, 0.5)),
            bearing_error_p90_deg: degrees(percentile(&self.bearing_errors, 0.9)),
            identity_accuracy: rate(self.identities_right, self.identities_checked),
        }
    }
}

/// One kind of object's results, as reported.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TallySummary {
    /// Truth objects (or frames) where it should be found.
    pub eligible: u32,
    /// How many were found.
    pub detected: u32,
    /// detected / eligible.
    pub detection_rate: Option<f64>,
    /// Chances for a false report.
    pub negatives: u32,
    /// False reports.
    pub false_positives: u32,
    /// false_positives / negatives.
    pub false_positive_rate: Option<f64>,
    /// How many detections had their errors measured.
    pub errors_measured: usize,
    /// Median relative distance error.
    pub distance_error_median: Option<f64>,
    /// 90th-percentile relative distance error.
    pub distance_error_p90: Option<f64>,
    /// Median bearing error, degrees.
    pub bearing_error_median_deg: Option<f64>,
    /// 90th-percentile bearing error, degrees.
    pub bearing_error_p90_deg: Option<f64>,
    /// Right identities / identities checked (markers only).
    pub identity_accuracy: Option<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_take_the_nearest_rank() {
        let values = [5.0, 1.0, 4.0, 2.0, 3.0];
        assert_eq!(percentile(&values, 0.5), Some(3.0));
        assert_eq!(percentile(&values, 0.9), Some(5.0));
        assert_eq!(percentile(&[], 0.5), None);
    }

    #[test]
    fn a_summary_has_rates_and_errors_in_degrees() {
        let mut tally = Tally { eligible: 4, detected: 3, negatives: 10, false_positives: 1, ..Tally::default() };
        tally.add_errors((1.1, 0.01), (1.0, 0.0));
        let summary = tally.summary();
        assert_eq!(summary.detection_rate, Some(0.75));
        assert_eq!(summary.false_positive_rate, Some(0.1));
        assert!((summary.distance_error_median.unwrap() - 0.1).abs() < 1e-12);
        assert!((summary.bearing_error_median_deg.unwrap() - 0.01f64.to_degrees()).abs() < 1e-12);
        assert_eq!(summary.identity_accuracy, None);
    }
}
