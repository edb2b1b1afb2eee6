//! Fitting noise to what the vision measures: the reports of one kind of landmark or object, each
//! compared with where the thing truly is, and each time one was in view, reported or not. Per kind,
//! a deviation model of distance (`fixed + a d + b d^2 + c / d`, the terms that fit best, none
//! negative) is fitted to robust spreads per distance bin (1.4826 times the median absolute error,
//! so that a rare misreading does not widen the model for all), and the detection rate is the share
//! of the sightings reported.

use cmpack_localization::{DistanceDeviation, LandmarkNoise, MIN_DEVIATION_DISTANCE, ObservationModel};
use serde::Serialize;

/// Width of a distance bin, metres.
pub const FIT_BIN_WIDTH: f64 = 0.25;
/// A bin with fewer reports than this is left out of the fit.
pub const FIT_MIN_BIN_REPORTS: usize = 20;
/// The least deviation a fit may give at zero distance (metres or radians): keeps it positive.
pub const FIT_MIN_FIXED: f64 = 1e-4;

/// One report compared with the truth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReportError {
    /// The landmark's true ground distance, metres.
    pub distance: f64,
    /// Measured minus true range, metres (none for a bearing-only report).
    pub range: Option<f64>,
    /// Measured minus true bearing, radians.
    pub bearing: f64,
}

/// One thing of a kind in view (by the modelled perception's test), and whether the vision reported it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sighting {
    /// Its true ground distance, metres.
    pub distance: f64,
    /// True when the vision reported it.
    pub detected: bool,
}

/// Everything gathered for one kind of landmark or object.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct KindSamples {
    /// Every report's errors.
    pub reports: Vec<ReportError>,
    /// Every time one was in view.
    pub sightings: Vec<Sighting>,
}

impl KindSamples {
    /// The share of the sightings the vision reported (0 for none).
    pub fn detection_rate(&self) -> f64 {
        let detected = self.sightings.iter().filter(|sighting| sighting.detected).count();
        if self.sightings.is_empty() { 0.0 } else { detected as f64 / self.sightings.len() as f64 }
    }

    /// The samples of things no farther than `distance`.
    pub fn within(&self, distance: f64) -> KindSamples {
        KindSamples {
            reports: self.reports.iter().filter(|report| report.distance <= distance).copied().collect(),
            sightings: self.sightings.iter().filter(|sighting| sighting.distance <= distance).copied().collect(),
        }
    }
}

/// One distance bin of a fit, as the fitted file records it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FitBin {
    /// The bin's middle, metres.
    pub distance: f64,
    /// Reports in the bin.
    pub reports: usize,
    /// Robust spread of the range error, metres.
    pub range_deviation: f64,
    /// Robust spread of the bearing error, radians.
    pub bearing_deviation: f64,
}

/// The fit of one kind, with the bins it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct KindFit {
    /// The fitted noise.
    pub noise: LandmarkNoise,
    /// The bins.
    pub bins: Vec<FitBin>,
    /// Median range error (bias), metres.
    pub range_bias: f64,
}

/// The median of `values` (NaN for none).
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    match values.len() {
        0 => f64::NAN,
        length if length % 2 == 1 => values[length / 2],
        length => (values[length / 2 - 1] + values[length / 2]) / 2.0,
    }
}

/// `1.4826 * median(|errors|)`: the deviation of a Gaussian with that median absolute value.
fn robust_spread(errors: impl Iterator<Item = f64>) -> f64 {
    let mut magnitudes: Vec<f64> = errors.map(f64::abs).collect();
    1.4826 * median(&mut magnitudes)
}

/// The deviation model's terms as functions of distance: `1, d, d^2, 1/d`.
const TERMS: [fn(f64) -> f64; 4] = [|_| 1.0, |d| d, |d| d * d, |d| 1.0 / d];

/// The weighted least-squares fit of the terms in `chosen` (the fixed term always, pinned at
/// `pinned_fixed` when given) to `(distance, deviation, weight)`; `None` when it is singular.
fn least_squares(points: &[(f64, f64, f64)], chosen: &[usize], pinned_fixed: Option<f64>) -> Option<[f64; 4]> {
    let free: Vec<usize> = chosen.iter().copied().filter(|&term| term != 0 || pinned_fixed.is_none()).collect();
    let rows = points.len();
    let design = nalgebra::DMatrix::from_fn(rows, free.len(), |row, column| {
        let (distance, _, weight) = points[row];
        weight.sqrt() * TERMS[free[column]](distance.max(MIN_DEVIATION_DISTANCE))
    });
    let target = nalgebra::DVector::from_fn(rows, |row, _| {
        let (_, deviation, weight) = points[row];
        weight.sqrt() * (deviation - pinned_fixed.unwrap_or(0.0))
    });
    let solution = (design.transpose() * &design).try_inverse()? * design.transpose() * target;
    let mut coefficients = [0.0; 4];
    coefficients[0] = pinned_fixed.unwrap_or(0.0);
    for (column, &term) in free.iter().enumerate() {
        coefficients[term] = solution[column];
    }
    Some(coefficients)
}

/// The deviation model fitted to `(distance, deviation, count)` per bin, relative errors weighted
/// by the counts: of every choice of terms (the fixed one always), the one with the least error
/// whose coefficients are all zero or more, the fixed one at least [`FIT_MIN_FIXED`].
pub fn fit_deviation(bins: &[(f64, f64, f64)]) -> DistanceDeviation {
    let points: Vec<(f64, f64, f64)> = bins
        .iter()
        .filter(|(_, deviation, count)| *deviation > 0.0 && *count > 0.0)
        .map(|&(distance, deviation, count)| (distance, deviation, count / (deviation * deviation)))
        .collect();
    let error = |coefficients: &[f64; 4]| -> f64 {
        points
            .iter()
            .map(|&(distance, deviation, weight)| {
                let distance = distance.max(MIN_DEVIATION_DISTANCE);
                let fitted: f64 = TERMS.iter().zip(coefficients).map(|(term, c)| c * term(distance)).sum();
                weight * (fitted - deviation).powi(2)
            })
            .sum()
    };
    let mut best: Option<([f64; 4], f64)> = None;
    for subset in 0u32..8 {
        let chosen: Vec<usize> =
            std::iter::once(0).chain((1..4).filter(|term| subset & (1 << (term - 1)) != 0)).collect();
        let free = least_squares(&points, &chosen, None);
        let fitted = match free {
            Some(coefficients) if coefficients[0] >= FIT_MIN_FIXED => Some(coefficients),
            _ => least_squares(&points, &chosen, Some(FIT_MIN_FIXED)),
        };
        let Some(coefficients) = fitted.filter(|c| c.iter().all(|value| value.is_finite() && *value >= 0.0)) else {
            continue;
        };
        let candidate_error = error(&coefficients);
        if best.is_none_or(|(_, best_error)| candidate_error < best_error) {
            best = Some((coefficients, candidate_error));
        }
    }
    let [fixed, per_metre, per_square_metre, inverse] = best.map_or([FIT_MIN_FIXED, 0.0, 0.0, 0.0], |(c, _)| c);
    DistanceDeviation { fixed, per_metre, per_square_metre, inverse }
}

/// Fits one kind's noise to its samples.
pub fn fit_kind(samples: &KindSamples) -> KindFit {
    let mut bins = Vec::new();
    let top = samples.reports.iter().map(|report| report.distance).fold(0.0, f64::max);
    let bin_count = (top / FIT_BIN_WIDTH).ceil() as usize;
    for bin in 0..bin_count {
        let (low, high) = (bin as f64 * FIT_BIN_WIDTH, (bin + 1) as f64 * FIT_BIN_WIDTH);
        let inside: Vec<&ReportError> =
            samples.reports.iter().filter(|report| report.distance >= low && report.distance < high).collect();
        if inside.len() < FIT_MIN_BIN_REPORTS {
            continue;
        }
        bins.push(FitBin {
            distance: (low + high) / 2.0,
            reports: inside.len(),
            range_deviation: robust_spread(inside.iter().filter_map(|report| report.range)),
            bearing_deviation: robust_spread(inside.iter().map(|report| report.bearing)),
        });
    }
    let per_bin = |value: fn(&FitBin) -> f64| -> Vec<(f64, f64, f64)> {
        bins.iter().map(|bin| (bin.distance, value(bin), bin.reports as f64)).collect()
    };
    let mut range_errors: Vec<f64> = samples.reports.iter().filter_map(|report| report.range).collect();
    KindFit {
        noise: LandmarkNoise {
            range: fit_deviation(&per_bin(|bin| bin.range_deviation)),
            bearing: fit_deviation(&per_bin(|bin| bin.bearing_deviation)),
            detection_rate: samples.detection_rate(),
        },
        bins,
        range_bias: median(&mut range_errors),
    }
}

/// The fitted model of both kinds.
pub fn fit_observation_model(samples: &[KindSamples; 2]) -> (ObservationModel, [KindFit; 2]) {
    let fits = [fit_kind(&samples[0]), fit_kind(&samples[1])];
    (ObservationModel { marker: fits[0].noise, goal_edge: fits[1].noise }, fits)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_pcg::Pcg64Mcg;

    #[test]
    fn the_terms_a_spread_was_made_of_are_found_again_and_kept_positive() {
        let made = DistanceDeviation { fixed: 0.002, per_metre: 0.0, per_square_metre: 0.006, inverse: 0.001 };
        let bins: Vec<(f64, f64, f64)> =
            (1..16).map(|step| f64::from(step) * 0.25).map(|d| (d, made.at(d), 50.0)).collect();
        let fitted = fit_deviation(&bins);
        for (distance, deviation, _) in &bins {
            assert!((fitted.at(*distance) - deviation).abs() < 1e-9 * deviation.max(1.0), "{fitted:?}");
        }
        let falling: Vec<(f64, f64, f64)> =
            (1..5).map(|step| (f64::from(step), 0.1 - 0.02 * f64::from(step), 1.0)).collect();
        let fitted = fit_deviation(&falling);
        assert!(
            fitted.fixed >= FIT_MIN_FIXED
                && fitted.per_metre >= 0.0
                && fitted.per_square_metre >= 0.0
                && fitted.inverse >= 0.0
        );
        assert_eq!(fit_deviation(&[]), DistanceDeviation::linear(FIT_MIN_FIXED, 0.0));
    }

    #[test]
    fn the_robust_spread_of_gaussian_errors_is_their_deviation_and_ignores_a_few_wild_ones() {
        let mut rng = Pcg64Mcg::seed_from_u64(4);
        let mut errors: Vec<f64> = (0..5000).map(|_| 0.05 * rng.sample::<f64, _>(rand_distr::StandardNormal)).collect();
        errors.extend([5.0; 50]);
        let spread = robust_spread(errors.into_iter());
        assert!((spread - 0.05).abs() < 0.003, "{spread}");
    }
}
