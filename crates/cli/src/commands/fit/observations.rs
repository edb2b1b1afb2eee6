//! `cmpack fit observations`: fits the observation model of localization to what the vision
//! measures on rendered frames, and writes it as `config/localization/observations.toml` is written.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use cmpack_field::Field;
use cmpack_sim::localization_eval::LocalizationEvalParameters;
use cmpack_sim::perception::{
    OBSERVATION_FIT_FRAMES, OBSERVATION_FIT_SEED, fit_observation_model, fitted_model_file, gather_landmark_reports,
};

use super::{MAX_FIT_FRAMES, check_fit_bins, check_fit_output, deviation_summary, view_progress};
use crate::output::{say, write_atomically};
use crate::values::{seed, whole_number};

/// Fits the landmarks' range and bearing deviations and detection rates.
#[derive(Debug, Args)]
pub struct FitObservationsArgs {
    /// How many random views to render (poses on the carpet, head angles of the evaluation's scan),
    /// 1 to 1000000; the fit needs a few thousand.
    #[arg(long, default_value_t = OBSERVATION_FIT_FRAMES, allow_hyphen_values = true, value_parser = whole_number::<u32>(1, u64::from(MAX_FIT_FRAMES)))]
    frames: u32,
    /// Seed of the views and the camera noise.
    #[arg(long, default_value_t = OBSERVATION_FIT_SEED, allow_hyphen_values = true, value_parser = seed)]
    seed: u64,
    /// The fitted model, TOML.
    #[arg(short = 'o', long = "output", value_name = "OBSERVATIONS.toml")]
    output: PathBuf,
}

impl FitObservationsArgs {
    /// Renders, sees, fits, prints the bins and writes the file.
    pub fn run(self) -> Result<()> {
        check_fit_output(&self.output)?;
        let field = Field::default();
        let frames = self.frames as usize;
        let parameters = LocalizationEvalParameters::default();
        let progress = view_progress(frames)?;
        let samples =
            gather_landmark_reports(frames, self.seed, &field, &parameters, |done| progress.set_position(done as u64))?;
        progress.finish_and_clear();
        let (_, fits) = fit_observation_model(&samples);
        for (name, fit) in [("markers", &fits[0]), ("goal edges", &fits[1])] {
            check_fit_bins(frames, name, fit.bins.len())?;
        }
        let text = fitted_model_file(self.frames, self.seed, &fits);
        write_atomically(&self.output, text.as_bytes())?;
        for (name, fit) in [("markers", &fits[0]), ("goal edges", &fits[1])] {
            say!(
                "{name}: reported {:.1}% of the times fully in view; deviation at 1 / 2 / 3.5 m: range {} m, bearing {} deg ({} bins)",
                100.0 * fit.noise.detection_rate,
                deviation_summary(&fit.noise.range, 1.0),
                deviation_summary(&fit.noise.bearing, 180.0 / std::f64::consts::PI),
                fit.bins.len()
            );
        }
        say!("wrote {}", self.output.display());
        Ok(())
    }
}
