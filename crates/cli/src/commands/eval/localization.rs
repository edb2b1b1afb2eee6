//! `cmpack eval localization`: one robot walks a random path of walk commands with its head
//! scanning, slipping as it goes and carried off every 20 s; PCBL and the particle filter localize
//! from the same odometry and the same landmarks (rendered frames through the whole vision, or
//! modelled percepts), and are scored against the truth, run by run and over all runs.

use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use cmpack_localization::{Localizer, Start};
use cmpack_sim::localization_eval::{
    FilterScores, LocalizationEvalParameters, PerceptionKind, RunRecord, RunSetup, pooled_scores,
    run_localization_eval, to_milliseconds,
};
use rayon::prelude::*;
use serde::Serialize;

use super::localization_plot::draw_run;
use super::localization_table::print_table;
use crate::commands::localization::filter_setup::{FilterKind, LocalizationSetup, LocalizationSetupArgs};
use crate::output::{PNG_ONLY, check_output_path, check_picture_path, write_atomically};
use crate::progress::counting_bar;
use crate::values::{number_above, seed, whole_number};

/// Longest run the command takes, seconds.
const MAX_SECONDS: f64 = 3600.0;
/// Most runs the command takes.
const MAX_RUNS: u32 = 1000;

/// Which filters to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FilterChoice {
    /// PCBL only.
    Pcbl,
    /// The particle filter only.
    Particles,
    /// Both, on the same runs, side by side.
    Both,
}

/// What the robot perceives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PerceptionChoice {
    /// Every camera frame rendered and run through the whole vision.
    Rendered,
    /// The vision's reports drawn from the truth with the fitted noise.
    Modelled,
}

/// Scores the localization filters on a walking, slipping, kidnapped robot.
#[derive(Debug, Args)]
pub struct EvalLocalizationArgs {
    /// How long each run walks, seconds (at most 3600).
    #[arg(long, default_value_t = 60.0, allow_hyphen_values = true, value_parser = number_above(0.0, MAX_SECONDS))]
    seconds: f64,
    /// Seed of the first run (path, slip, kidnaps, camera noise, particles); run k has seed S + k.
    #[arg(long, default_value_t = 0, allow_hyphen_values = true, value_parser = seed)]
    seed: u64,
    /// How many runs, 1 to 1000, on consecutive seeds, in parallel.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true, value_parser = whole_number::<u32>(1, u64::from(MAX_RUNS)))]
    runs: u32,
    /// Which filters.
    #[arg(long, value_enum, default_value = "both")]
    filter: FilterChoice,
    /// What the robot perceives.
    #[arg(long, value_enum, default_value = "rendered")]
    perception: PerceptionChoice,
    /// The evaluation's constants (TOML; see config/eval/localization.toml) instead of the built-in ones.
    #[arg(long, value_name = "EVAL.toml")]
    parameters: Option<PathBuf>,
    #[command(flatten)]
    setup: LocalizationSetupArgs,
    /// Writes the scores as JSON: pooled over the runs under "filters", each run under "per_run".
    #[arg(short = 'o', long = "output", value_name = "REPORT.json")]
    output: Option<PathBuf>,
    /// Draws the first run: the true path, each filter's estimated path and its covariance ellipses (PNG).
    #[arg(long, value_name = "PATH.png")]
    plot: Option<PathBuf>,
}

/// One run in the report.
#[derive(Debug, Serialize)]
struct RunReport {
    seed: u64,
    kidnaps_s: Vec<f64>,
    camera_frames: usize,
    frames_with_landmarks: usize,
    filters: std::collections::BTreeMap<String, FilterScores>,
}

/// The `--output` document.
#[derive(Debug, Serialize)]
struct LocalizationReport {
    filters: std::collections::BTreeMap<String, FilterScores>,
    seconds: f64,
    seed: u64,
    runs: u32,
    perception: &'static str,
    per_run: Vec<RunReport>,
}

impl EvalLocalizationArgs {
    /// Runs the evaluation, prints the table, writes the report and the picture.
    pub fn run(self) -> Result<()> {
        if self.seed.checked_add(u64::from(self.runs) - 1).is_none() {
            bail!("--seed {} with --runs {}: the seeds would run past {}", self.seed, self.runs, u64::MAX);
        }
        if let Some(path) = &self.plot {
            check_picture_path(path, "--plot", PNG_ONLY)?;
            check_output_path(path, "--plot")?;
        }
        if let Some(path) = &self.output {
            check_output_path(path, "-o")?;
        }
        self.setup.check_used_by(self.filter != FilterChoice::Pcbl)?;
        let setup = self.setup.load()?;
        let parameters = match &self.parameters {
            Some(path) => LocalizationEvalParameters::from_toml_file(path)?,
            None => LocalizationEvalParameters::default(),
        };
        let kinds = match self.filter {
            FilterChoice::Pcbl => vec![FilterKind::Pcbl],
            FilterChoice::Particles => vec![FilterKind::Particles],
            FilterChoice::Both => vec![FilterKind::Pcbl, FilterKind::Particles],
        };
        let perception = match self.perception {
            PerceptionChoice::Rendered => PerceptionKind::Rendered,
            PerceptionChoice::Modelled => PerceptionKind::Modelled,
        };
        let records = self.run_all(&setup, &parameters, &kinds, perception)?;
        let pooled = pooled_scores(&records, &parameters);
        print_table(&records, &pooled, perception_name(perception), &parameters)?;
        let pooled: std::collections::BTreeMap<String, FilterScores> = pooled.into_iter().collect();
        if let Some(path) = &self.plot {
            write_atomically(path, &draw_run(&records[0], &setup.field)?)?;
        }
        if let Some(path) = &self.output {
            let report = LocalizationReport {
                filters: pooled,
                seconds: self.seconds,
                seed: self.seed,
                runs: self.runs,
                perception: perception_name(perception),
                per_run: records.iter().map(run_report).collect(),
            };
            let mut json = serde_json::to_vec_pretty(&report)?;
            json.push(b'\n');
            write_atomically(path, &json)?;
        }
        Ok(())
    }

    fn run_all(
        &self,
        setup: &LocalizationSetup,
        parameters: &LocalizationEvalParameters,
        kinds: &[FilterKind],
        perception: PerceptionKind,
    ) -> Result<Vec<RunRecord>> {
        let progress = counting_bar(u64::from(self.runs), "runs")?;
        progress.set_message(format!("of {} s each", self.seconds));
        progress.enable_steady_tick(std::time::Duration::from_millis(500));
        let records = (0..u64::from(self.runs))
            .into_par_iter()
            .map(|index| {
                let seed = self.seed + index;
                let filters: Vec<(String, Box<dyn Localizer + Send>)> = kinds
                    .iter()
                    .map(|&kind| (kind.name().to_owned(), setup.filter(kind, Start::Unknown, seed)))
                    .collect();
                let run = RunSetup { seconds: self.seconds, seed, perception };
                let record = run_localization_eval(run, &setup.field, setup.observation_model, parameters, filters)
                    .map_err(|error| anyhow::anyhow!("run with seed {seed}: {error}"))?;
                progress.inc(1);
                Ok(record)
            })
            .collect();
        progress.finish_and_clear();
        records
    }
}

fn perception_name(perception: PerceptionKind) -> &'static str {
    match perception {
        PerceptionKind::Rendered => "rendered",
        PerceptionKind::Modelled => "modelled",
    }
}

fn run_report(record: &RunRecord) -> RunReport {
    RunReport {
        seed: record.setup.seed,
        kidnaps_s: record.kidnaps.iter().map(|&time| to_milliseconds(time)).collect(),
        camera_frames: record.frames.0,
        frames_with_landmarks: record.frames.1,
        filters: record.filters.iter().map(|filter| (filter.name.clone(), filter.scores.clone())).collect(),
    }
}
