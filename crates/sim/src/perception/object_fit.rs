//! Fitting the ball's and the robots' noise: the range out to which the vision reports a kind at
//! all (the far edge of the last distance bin, counting out from the robot, in which it reports at
//! least [`FIT_MIN_DETECTION_RATE`] of the sightings; bins widen where sightings are sparse), then,
//! within that range, the detection rate and the deviations as the landmarks' are fitted.

use crate::perception::{
    FIT_BIN_WIDTH, FIT_MIN_BIN_REPORTS, KindFit, KindSamples, ObjectNoise, PerceptionNoise, fit_kind,
};

/// A distance bin in which the vision reports less than this share of the sightings ends the range.
pub const FIT_MIN_DETECTION_RATE: f64 = 0.5;

/// One distance bin of the sightings, as the fitted file records it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetectionBin {
    /// Where the bin starts, metres.
    pub low: f64,
    /// Where it ends, metres.
    pub high: f64,
    /// Sightings in the bin.
    pub sightings: usize,
    /// The share of them reported.
    pub detection_rate: f64,
}

/// The fit of one kind of object, with what it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectFit {
    /// The fitted noise.
    pub noise: ObjectNoise,
    /// The fit of the deviations and the detection rate within the range, with its bins.
    pub within_range: KindFit,
    /// The sightings' bins.
    pub detection_bins: Vec<DetectionBin>,
}

/// The sightings of `samples` in bins, nearest first: each [`FIT_BIN_WIDTH`] wide, or as many
/// widths as it takes to hold [`FIT_MIN_BIN_REPORTS`] sightings where they are sparse; sightings
/// beyond the last full bin are left out.
fn detection_bins(samples: &KindSamples) -> Vec<DetectionBin> {
    let mut distances: Vec<(f64, bool)> =
        samples.sightings.iter().map(|sighting| (sighting.distance, sighting.detected)).collect();
    distances.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut bins = Vec::new();
    let (mut low, mut first) = (0.0, 0);
    while first < distances.len() {
        let mut high = low + FIT_BIN_WIDTH;
        let end = loop {
            let end = first + distances[first..].partition_point(|(distance, _)| *distance < high);
            if end - first >= FIT_MIN_BIN_REPORTS || end == distances.len() {
                break end;
            }
            high += FIT_BIN_WIDTH;
        };
        if end - first < FIT_MIN_BIN_REPORTS {
            break;
        }
        let detected = distances[first..end].iter().filter(|(_, detected)| *detected).count();
        bins.push(DetectionBin {
            low,
            high,
            sightings: end - first,
            detection_rate: detected as f64 / (end - first) as f64,
        });
        (low, first) = (high, end);
    }
    bins
}

/// Fits one kind's noise to its samples.
pub fn fit_object(samples: &KindSamples) -> ObjectFit {
    let detection_bins = detection_bins(samples);
    let max_range = detection_bins
        .iter()
        .take_while(|bin| bin.detection_rate >= FIT_MIN_DETECTION_RATE)
        .last()
        .map_or(0.0, |bin| bin.high);
    let within_range = fit_kind(&samples.within(max_range));
    let noise = ObjectNoise {
        detection_rate: within_range.noise.detection_rate,
        max_range,
        range: within_range.noise.range,
        bearing: within_range.noise.bearing,
    };
    ObjectFit { noise, within_range, detection_bins }
}

/// The fitted noise of the ball and the robots, from their samples in that order.
pub fn fit_perception_noise(samples: &[KindSamples; 2]) -> (PerceptionNoise, [ObjectFit; 2]) {
    let fits = [fit_object(&samples[0]), fit_object(&samples[1])];
    (PerceptionNoise { ball: fits[0].noise, robot: fits[1].noise }, fits)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::perception::{ReportError, Sighting};
    use cmpack_localization::DistanceDeviation;
    use rand::{RngExt, SeedableRng};
    use rand_distr::StandardNormal;
    use rand_pcg::Pcg64Mcg;

    #[test]
    fn the_fit_recovers_the_noise_synthetic_reports_were_drawn_with() {
        let range = DistanceDeviation { fixed: 0.005, per_metre: 0.0, per_square_metre: 0.02, inverse: 0.0 };
        let bearing = DistanceDeviation { fixed: 0.01, per_metre: 0.0, per_square_metre: 0.0, inverse: 0.004 };
        let (detection_rate, max_range) = (0.8, 2.5);
        let mut rng = Pcg64Mcg::seed_from_u64(11);
        let mut samples = KindSamples::default();
        for _ in 0..40_000 {
            let distance = rng.random_range(0.2..3.5);
            let detected = rng.random_bool(if distance <= max_range { detection_rate } else { 0.1 });
            samples.sightings.push(Sighting { distance, detected });
            if detected {
                let (range_error, bearing_error): (f64, f64) = (rng.sample(StandardNormal), rng.sample(StandardNormal));
                samples.reports.push(ReportError {
                    distance,
                    range: Some(range.at(distance) * range_error),
                    bearing: bearing.at(distance) * bearing_error,
                });
            }
        }
        let fit = fit_object(&samples);
        assert_eq!(fit.noise.max_range, max_range);
        // About 25 000 sightings within the range: the rate's deviation is 0.0025.
        assert!((fit.noise.detection_rate - detection_rate).abs() < 0.01, "{}", fit.noise.detection_rate);
        // Each bin's robust spread is off by about 3% (some 900 reports a bin); the fitted curve,
        // through all of them, within 10% everywhere.
        for distance in [0.5, 1.0, 1.5, 2.0, 2.4] {
            for (what, fitted, made) in [("range", fit.noise.range, range), ("bearing", fit.noise.bearing, bearing)] {
                let ratio = fitted.at(distance) / made.at(distance);
                assert!((ratio - 1.0).abs() < 0.1, "{what} at {distance} m: {fitted:?} against {made:?}");
            }
        }
    }

    #[test]
    fn sparse_far_sightings_share_a_wider_bin_and_the_few_beyond_the_last_are_left_out() {
        let mut sightings: Vec<Sighting> =
            (0..40).map(|index| Sighting { distance: 0.1 + 0.002 * f64::from(index), detected: true }).collect();
        sightings
            .extend((0..20).map(|index| Sighting { distance: 1.0 + 0.05 * f64::from(index), detected: index < 15 }));
        sightings.extend((0..5).map(|_| Sighting { distance: 3.0, detected: false }));
        let bins = detection_bins(&KindSamples { reports: vec![], sightings });
        assert_eq!(bins.len(), 2, "{bins:?}");
        assert_eq!((bins[0].low, bins[0].high, bins[0].sightings, bins[0].detection_rate), (0.0, 0.25, 40, 1.0));
        assert_eq!((bins[1].low, bins[1].high, bins[1].sightings, bins[1].detection_rate), (0.25, 2.0, 20, 0.75));
    }

    #[test]
    fn a_kind_never_seen_has_no_range() {
        let samples =
            KindSamples { reports: vec![], sightings: vec![Sighting { distance: 1.0, detected: false }; 100] };
        let fit = fit_object(&samples);
        assert_eq!((fit.noise.max_range, fit.noise.detection_rate), (0.0, 0.0));
    }
}
