//! `cmpack fit observations`: fits the observation model of localization to what the vision
//! measures on rendered frames, and writes it as `config/localization/observations.toml` is written.

use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::Args;
use cmpack_field::Field;
use cmpack_localization::DistanceDeviation;
use cmpack_sim::localization_eval::LocalizationEvalParameters;
use cmpack_sim::perception::{
    FIT_MIN_BIN_REPORTS, OBSERVATION_FIT_FRAMES, OBSERVATION_FIT_SEED, fit_observation_model, fitted_model_file,
    gather_landmark_reports,
};

use crate::output::{check_output_path, write_atomically};

/// The fit needs reports in at least this many distance bins of each kind.
const MIN_FIT_BINS: usize = 3;

/// Most views the command renders.
const MAX_FRAMES: u32 = 1_000_000;

/// Fits the landmarks' range and bearing deviations and detection rates.
#[derive(Debug, Args)]
pub struct FitObservationsArgs {
    /// How many random views to render (poses on the carpet, head angles of the evaluation's scan),
    /// 1 to 1000000; the fit needs a few thousand.
    #[arg(long, default_value_t = OBSERVATION_FIT_FRAMES, allow_hyphen_values = true, value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_FRAMES)))]
    frames: u32,
    /// Seed of the views and the camera noise.
    #[arg(long, default_value_t = OBSERVATION_FIT_SEED, allow_hyphen_values = true)]
    seed: u64,
    /// The fitted model, TOML.
    #[arg(short = 'o', long = "output", value_name = "OBSERVATIONS.toml")]
    output: PathBuf,
}

impl FitObservationsArgs {
    /// Renders, sees, fits, prints the bins and writes the file.
    pub fn run(self) -> Result<()> {
        if self.output.extension().and_then(|extension| extension.to_str()) != Some("toml") {
            bail!("-o {}: the model is a TOML file; name it .toml", self.output.display());
        }
        check_output_path(&self.output, "-o")?;
        let field = Field::default();
        let frames = self.frames as usize;
        let report_every = (frames / 10).max(1);
        let samples =
            gather_landmark_reports(frames, self.seed, &field, &LocalizationEvalParameters::default(), |done| {
                if done % report_every == 0 {
                    eprintln!("{done} / {frames} views");
                }
            })?;
        let (_, fits) = fit_observation_model(&samples);
        for (name, fit) in [("markers", &fits[0]), ("goal edges", &fits[1])] {
            if fit.bins.len() < MIN_FIT_BINS {
                bail!(
                    "{frames} views gave {name} in only {} distance bins of {FIT_MIN_BIN_REPORTS} reports or more; \
                     the fit needs {MIN_FIT_BINS}: render more views (--frames)",
                    fit.bins.len()
                );
            }
        }
        let text = fitted_model_file(self.frames, self.seed, &fits);
        write_atomically(&self.output, text.as_bytes())?;
        for (name, fit) in [("markers", &fits[0]), ("goal edges", &fits[1])] {
            let at = |deviation: &DistanceDeviation, scale: f64| {
                [1.0, 2.0, 3.5].map(|distance| format!("{:.3}", deviation.at(distance) * scale)).join(" / ")
            };
            println!(
                "{name}: reported {:.1}% of the times fully in view; deviation at 1 / 2 / 3.5 m: range {} m, bearing {} deg ({} bins)",
                100.0 * fit.noise.detection_rate,
                at(&fit.noise.range, 1.0),
                at(&fit.noise.bearing, 180.0 / std::f64::consts::PI),
                fit.bins.len()
            );
        }
        println!("wrote {}", self.output.display());
        Ok(())
    }
}
