//! `cmpack fit perception`: fits the noise of the ball and the robots in modelled perception to
//! what the vision measures on rendered game views, and writes it as `config/sim/perception.toml`
//! is written.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use cmpack_field::Field;
use cmpack_sim::perception::{
    PERCEPTION_FIT_FRAMES, PERCEPTION_FIT_SEED, fit_perception_noise, fitted_perception_file, gather_object_reports,
};

use super::{MAX_FIT_FRAMES, check_fit_bins, check_fit_output, deviation_summary, view_progress};
use crate::output::{say, write_atomically};
use crate::values::{seed, whole_number};

/// Fits the ball's and the robots' ranges, detection rates and range and bearing deviations.
#[derive(Debug, Args)]
pub struct FitPerceptionArgs {
    /// How many random game views to render (as `cmpack eval vision` makes them), 1 to 1000000;
    /// the fit needs a few thousand.
    #[arg(long, default_value_t = PERCEPTION_FIT_FRAMES, allow_hyphen_values = true, value_parser = whole_number::<u32>(1, u64::from(MAX_FIT_FRAMES)))]
    frames: u32,
    /// Seed of the views and the camera noise.
    #[arg(long, default_value_t = PERCEPTION_FIT_SEED, allow_hyphen_values = true, value_parser = seed)]
    seed: u64,
    /// The fitted noise, TOML.
    #[arg(short = 'o', long = "output", value_name = "PERCEPTION.toml")]
    output: PathBuf,
}

impl FitPerceptionArgs {
    /// Renders, sees, fits, prints the figures and writes the file.
    pub fn run(self) -> Result<()> {
        check_fit_output(&self.output)?;
        let frames = self.frames as usize;
        let progress = view_progress(frames)?;
        let samples =
            gather_object_reports(frames, self.seed, &Field::default(), |done| progress.set_position(done as u64))?;
        progress.finish_and_clear();
        let (_, fits) = fit_perception_noise(&samples);
        for (name, fit) in [("the ball", &fits[0]), ("robots", &fits[1])] {
            check_fit_bins(frames, name, fit.within_range.bins.len())?;
        }
        let text = fitted_perception_file(self.frames, self.seed, &fits);
        write_atomically(&self.output, text.as_bytes())?;
        for (name, fit) in [("ball", &fits[0]), ("robots", &fits[1])] {
            say!(
                "{name}: reported {:.1}% of the times in view within {:.2} m; deviation at 1 / 2 / 3.5 m: range {} m, bearing {} deg ({} bins)",
                100.0 * fit.noise.detection_rate,
                fit.noise.max_range,
                deviation_summary(&fit.noise.range, 1.0),
                deviation_summary(&fit.noise.bearing, 180.0 / std::f64::consts::PI),
                fit.within_range.bins.len()
            );
        }
        say!("wrote {}", self.output.display());
        Ok(())
    }
}
