//! The side-by-side table `cmpack eval localization` prints of the filters' scores over all runs.

use crate::output::{say, say_part};
use cmpack_sim::localization_eval::{FilterScores, LocalizationEvalParameters, RunRecord, mean};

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
) -> anyhow::Result<()> {
    let seeds: Vec<u64> = records.iter().map(|record| record.setup.seed).collect();
    let frames: usize = records.iter().map(|record| record.frames.0).sum();
    let with_landmarks: usize = records.iter().map(|record| record.frames.1).sum();
    say!(
        "{} run(s) of {} s, seeds {:?}, {perception} perception; {frames} camera frames, {:.0}% with a landmark",
        records.len(),
        records.first().map_or(0.0, |record| record.setup.seconds),
        seeds,
        100.0 * with_landmarks as f64 / frames.max(1) as f64
    );
    say_part!("{:<40}", "");
    for (name, _) in pooled {
        say_part!("{name:>14}");
    }
    say!();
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
        say_part!("{label:<40}");
        for (_, scores) in pooled {
            say_part!("{:>14}", value(scores));
        }
        say!();
    }
    let kidnaps: usize = records.iter().map(|record| record.kidnaps.len()).sum();
    let never: Vec<String> = pooled
        .iter()
        .map(|(name, s)| format!("{name} {}", s.kidnap_recovery_s.iter().filter(|time| time.is_none()).count()))
        .collect();
    say!(
        "({kidnaps} kidnaps; not recovered before the next: {}; converged: within {} m and {} deg for {} s; errors while walking leave out {} s after the start and each kidnap)",
        never.join(", "),
        parameters.converged_position,
        parameters.converged_heading.to_degrees().round(),
        parameters.converged_hold,
        parameters.settle_time
    );
    Ok(())
}
