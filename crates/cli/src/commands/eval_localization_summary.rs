//! The localization evaluation's scores over all runs, and the side-by-side table it prints.

use cmpack_sim::localization_eval::{FilterRun, FilterScores, LocalizationEvalParameters, RunRecord, mean, percentile};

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

fn seconds(value: Option<f64>) -> String {
    value.map_or("never".to_owned(), |seconds| format!("{seconds:.2}"))
}

/// A number with `decimals` decimals, or `-` when there is none (NaN: no frame to average).
fn number(value: f64, decimals: usize) -> String {
    if value.is_nan() { "-".to_owned() } else { format!("{value:.decimals$}") }
}

/// Prints the filters side by side.
pub fn print_table(
    records: &[RunRecord],
    pooled: &[(String, FilterScores)],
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
    print!("{:<40}", "");
    for (name, _) in pooled {
        print!("{name:>14}");
    }
    println!();
    type Row = (&'static str, fn(&FilterScores) -> String);
    let rows: [Row; 9] = [
        ("position error while walking, mean (m)", |s| number(s.position_error_mean_m, 3)),
        ("position error while walking, p90 (m)", |s| number(s.position_error_p90_m, 3)),
        ("heading error while walking, mean (deg)", |s| number(s.heading_error_mean_deg, 2)),
        ("heading error while walking, p90 (deg)", |s| number(s.heading_error_p90_deg, 2)),
        ("converge from unknown, slowest run (s)", |s| seconds(s.converge_s)),
        ("kidnap recovery, slowest (s)", |s| {
            let times: Option<Vec<f64>> = s.kidnap_recovery_s.iter().copied().collect();
            match times {
                None => "never".to_owned(),
                Some(times) if times.is_empty() => "-".to_owned(),
                Some(times) => format!("{:.2}", times.iter().copied().fold(0.0, f64::max)),
            }
        }),
        ("kidnap recovery, mean (s)", |s| {
            let times: Vec<f64> = s.kidnap_recovery_s.iter().flatten().copied().collect();
            if times.is_empty() { "-".to_owned() } else { format!("{:.2}", mean(&times)) }
        }),
        ("sensor update, in the run (us)", |s| number(s.update_us, 2)),
        ("odometry update, in the run (us)", |s| number(s.motion_update_us, 2)),
    ];
    for (label, value) in rows {
        print!("{label:<40}");
        for (_, scores) in pooled {
            print!("{:>14}", value(scores));
        }
        println!();
    }
    let kidnaps: usize = records.iter().map(|record| record.kidnaps.len()).sum();
    let never: Vec<String> = pooled
        .iter()
        .map(|(name, s)| format!("{name} {}", s.kidnap_recovery_s.iter().filter(|time| time.is_none()).count()))
        .collect();
    println!(
        "({kidnaps} kidnaps; not recovered before the next: {}; converged: within {} m and {} deg for {} s; errors while walking leave out {} s after the start and each kidnap)",
        never.join(", "),
        parameters.converged_position,
        parameters.converged_heading.to_degrees().round(),
        parameters.converged_hold,
        parameters.settle_time
    );
}
