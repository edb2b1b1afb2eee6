//! The evaluation's scores over all runs: each filter's runs pooled into one set of scores.

use crate::localization_eval::{FilterRun, FilterScores, LocalizationEvalParameters, RunRecord, mean, percentile};

/// Each filter's scores over every run, in the runs' order of filters: errors pooled over all
/// frames while walking, the slowest convergence (`null` if any run never converged), every
/// recovery, and the mean update costs.
pub fn pooled_scores(records: &[RunRecord], parameters: &LocalizationEvalParameters) -> Vec<(String, FilterScores)> {
    let mut pooled = Vec::new();
    let Some(first) = records.first() else { return pooled };
    for (index, filter) in first.filters.iter().enumerate() {
        let runs: Vec<&FilterRun> = records.iter().filter_map(|record| record.filters.get(index)).collect();
        let walking: Vec<(f64, f64)> =
            runs.iter().flat_map(|run| run.track.walking_errors(parameters.settle_time)).collect();
        let positions: Vec<f64> = walking.iter().map(|error| error.0).collect();
        let headings: Vec<f64> = walking.iter().map(|error| error.1.to_degrees()).collect();
        let converged: Option<Vec<f64>> = runs.iter().map(|run| run.scores.converge_s).collect();
        pooled.push((
            filter.name.clone(),
            FilterScores {
                position_error_mean_m: mean(&positions),
                position_error_p90_m: percentile(&positions, 0.9),
                heading_error_mean_deg: mean(&headings),
                heading_error_p90_deg: percentile(&headings, 0.9),
                converge_s: converged.map(|times| times.iter().copied().fold(0.0, f64::max)),
                kidnap_recovery_s: runs.iter().flat_map(|run| run.scores.kidnap_recovery_s.clone()).collect(),
                update_us: mean(&runs.iter().map(|run| run.scores.update_us).collect::<Vec<_>>()),
                motion_update_us: mean(&runs.iter().map(|run| run.scores.motion_update_us).collect::<Vec<_>>()),
            },
        ));
    }
    pooled
}
