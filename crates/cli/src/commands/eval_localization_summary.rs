//! The localization evaluation's scores over all runs, and the side-by-side table it prints.

use std::collections::BTreeMap;

use cmpack_sim::localization_eval::{FilterRun, FilterScores, LocalizationEvalParameters, RunRecord, mean, percentile};

/// Each filter's scores over every run: errors pooled over all frames while walking, the slowest
/// convergence (`null` if any run never converged), every recovery, and the mean update costs.
pub fn pooled_scores(records: &[RunRecord], parameters: &LocalizationEvalParameters) -> BTreeMap<String, FilterScores> {
    let mut pooled = BTreeMap::new();
    let Some(first) = records.first() else { return pooled };
    for (index, filter) in first.filters.iter().enumerate() {
        let runs: Vec<&FilterRun> = records.iter().filter_map(|record| record.filters.get(index)).collect();
        let walking: Vec<(f64, f64)> =
            runs.iter().flat_map(|run| run.track.walking_errors(parameters.settle_time)).collect();
        let positions: Vec<f64> = walking.iter().map(|error| error.0).collect();
        let headings: Vec<f64> = walking.iter().map(|error| error.1.to_degrees()).collect();
        let converged: Option<Vec<f64>> = runs.iter().map(|run| run.scores.converge_s).collect();
        pooled.insert(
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
        );
    }
    pooled
}

fn seconds(value: Option<f64>) -> String {
    value.map_or("never".to_owned(), |seconds| format!("{seconds:.2}"))
}

/// Prints the filters side by side.
pub fn print_table(
    records: &[RunRecord],
    pooled: &BTreeMap<String, FilterScores>,
    perception: &str,
    parameters: &LocalizationEvalParameters,
) {
    let seeds: Vec<u64> = records.iter().map(|record| record.setup.seed).collect();
    let frames: usize = records.iter().map(|record| record.frames.0).sum();
    let with_landmarks: usize = records.iter().map(|record| record.frames.1).sum();
    println!(
        "{} run(s) of {} s, seeds {:?}, {perception} perception; {frames} camera frames, {:.0}% with a landmark",
        records.len(),
        records.first().map_or(0.0, |record| record.setup.seconds),
        seeds,
        100.0 * with_landmarks as f64 / frames.max(1) as f64
    );
    let names: Vec<&String> = pooled.keys().collect();
    print!("{:<38}", "");
    for name in &names {
        print!("{name:>14}");
    }
    println!();
    type Row = (&'static str, fn(&FilterScores) -> String);
    let rows: [Row; 9] = [
        ("position error while walking, mean (m)", |s| format!("{:.3}", s.position_error_mean_m)),
        ("position error while walking, p90 (m)", |s| format!("{:.3}", s.position_error_p90_m)),
        ("heading error while walking, mean (deg)", |s| format!("{:.2}", s.heading_error_mean_deg)),
        ("heading error while walking, p90 (deg)", |s| format!("{:.2}", s.heading_error_p90_deg)),
        ("converge from unknown, slowest run (s)", |s| seconds(s.converge_s)),
        ("kidnap recovery, slowest (s)", |s| {
            let times: Option<Vec<f64>> = s.kidnap_recovery_s.iter().copied().collect();
            times.map_or("never".to_owned(), |times| format!("{:.2}", times.iter().copied().fold(0.0, f64::max)))
        }),
        ("kidnap recovery, mean (s)", |s| {
            let times: Vec<f64> = s.kidnap_recovery_s.iter().flatten().copied().collect();
            if times.is_empty() { "-".to_owned() } else { format!("{:.2}", mean(&times)) }
        }),
        ("sensor update (us)", |s| format!("{:.2}", s.update_us)),
        ("odometry update (us)", |s| format!("{:.3}", s.motion_update_us)),
    ];
    for (label, value) in rows {
        print!("{label:<38}");
        for name in &names {
            print!("{:>14}", value(&pooled[*name]));
        }
        println!();
    }
    let never: usize = pooled.values().map(|s| s.kidnap_recovery_s.iter().filter(|time| time.is_none()).count()).sum();
    let kidnaps: usize = pooled.values().map(|s| s.kidnap_recovery_s.len()).sum();
    println!(
        "({kidnaps} kidnaps over the filters, {never} without recovery before the next; converged: within {} m and {} deg for {} s; errors while walking leave out {} s after the start and each kidnap)",
        parameters.converged_position,
        parameters.converged_heading.to_degrees().round(),
        parameters.converged_hold,
        parameters.settle_time
    );
}
