//! `cmpack eval vision`: renders random, plausible game views with sensor noise, runs the whole
//! vision on each through the true head pose, and scores what it reports against the truth (see
//! `cmpack_sim::vision_eval` for what counts).

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use cmpack_sim::vision_eval::{VisionReport, run_vision_eval};
use cmpack_vision::objects::ObjectParameters;

use crate::output::{check_output_paths, say, write_atomically};
use crate::progress::counting_bar;
use crate::values::{seed, whole_number};

/// Scores the high-level vision over random rendered views.
#[derive(Debug, Args)]
pub struct EvalVisionArgs {
    /// How many views to render.
    #[arg(long, default_value_t = 2000, allow_hyphen_values = true, value_parser = whole_number::<u32>(1, u64::from(u32::MAX)))]
    frames: u32,
    /// Seed of the scenes and the sensor noise.
    #[arg(long, default_value_t = 0, allow_hyphen_values = true, value_parser = seed)]
    seed: u64,
    /// The detectors' parameter file (TOML) instead of the built-in defaults.
    #[arg(long, value_name = "OBJECTS.toml")]
    parameters: Option<PathBuf>,
    /// Writes the results as JSON.
    #[arg(short = 'o', long = "output", value_name = "REPORT.json")]
    output: Option<PathBuf>,
}

impl EvalVisionArgs {
    /// Renders, sees and scores every view, then prints the table and writes the JSON.
    pub fn run(self) -> Result<()> {
        check_output_paths(&[(self.output.as_deref(), "--output")])?;
        let parameters = match &self.parameters {
            Some(path) => ObjectParameters::from_toml_file(path)?,
            None => ObjectParameters::default(),
        };
        let progress = counting_bar(u64::from(self.frames), "frames")?;
        let report =
            run_vision_eval(self.frames, self.seed, parameters, |done| progress.set_position(u64::from(done)))?;
        progress.finish_and_clear();
        print_table(&report)?;
        if let Some(path) = &self.output {
            let mut json = serde_json::to_vec_pretty(&report)?;
            json.push(b'\n');
            write_atomically(path, &json)?;
        }
        Ok(())
    }
}

fn print_table(report: &VisionReport) -> anyhow::Result<()> {
    let percent = |value: Option<f64>| value.map_or("-".to_owned(), |v| format!("{:.1}%", 100.0 * v));
    let degrees = |value: Option<f64>| value.map_or("-".to_owned(), |v| format!("{v:.2}"));
    say!("{} frames, seed {}", report.frames, report.seed);
    say!(
        "{:<12} {:>9} {:>9} {:>9} {:>11} {:>10} {:>9} {:>10} {:>9} {:>9}",
        "object",
        "eligible",
        "found",
        "rate",
        "false",
        "false rate",
        "dist med",
        "dist p90",
        "bear med",
        "bear p90"
    );
    let rows = [
        ("ball", &report.ball),
        ("markers", &report.markers),
        ("goal edges", &report.goal_edges),
        ("goal centres", &report.goal_centres),
        ("robots", &report.robots),
    ];
    for (name, tally) in rows {
        say!(
            "{:<12} {:>9} {:>9} {:>9} {:>5} / {:<5} {:>10} {:>9} {:>10} {:>9} {:>9}",
            name,
            tally.eligible,
            tally.detected,
            percent(tally.detection_rate),
            tally.false_positives,
            tally.negatives,
            percent(tally.false_positive_rate),
            percent(tally.distance_error_median),
            percent(tally.distance_error_p90),
            degrees(tally.bearing_error_median_deg),
            degrees(tally.bearing_error_p90_deg),
        );
    }
    say!("marker identity accuracy: {}", percent(report.markers.identity_accuracy));
    say!("(bearing errors in degrees; ball errors within 1.5 m; false rate of the ball over frames without one)");
    Ok(())
}
