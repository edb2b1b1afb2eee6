//! `cmpack fit`: fits models to what the system measures, one target each, and what the fits share:
//! the output file's checks, the progress over the views, the bins a fit needs and the summary of a
//! fitted deviation.

use std::path::Path;

use anyhow::{Result, bail};
use clap::Subcommand;
use cmpack_localization::DistanceDeviation;
use cmpack_sim::perception::FIT_MIN_BIN_REPORTS;

mod observations;
mod perception;

use observations::FitObservationsArgs;
use perception::FitPerceptionArgs;

use crate::output::check_output_path;
use crate::progress::counting_bar;
use indicatif::ProgressBar;

/// The fit needs reports in at least this many distance bins of each kind.
pub const MIN_FIT_BINS: usize = 3;

/// Most views a fit renders.
pub const MAX_FIT_FRAMES: u32 = 1_000_000;

/// The distances, metres, at which a fitted deviation is summed up.
const SUMMARY_DISTANCES: [f64; 3] = [1.0, 2.0, 3.5];

/// What to fit.
#[derive(Debug, Subcommand)]
pub enum FitTarget {
    /// The observation model of localization (landmark range and bearing deviations, detection
    /// rates) from the whole vision on rendered views.
    Observations(FitObservationsArgs),
    /// The noise of the ball and the robots in modelled perception (ranges, detection rates, range
    /// and bearing deviations) from the whole vision on rendered game views.
    Perception(FitPerceptionArgs),
}

impl FitTarget {
    /// Runs the chosen fit.
    pub fn run(self) -> Result<()> {
        match self {
            FitTarget::Observations(arguments) => arguments.run(),
            FitTarget::Perception(arguments) => arguments.run(),
        }
    }
}

/// Refuses an output that is not a `.toml` file in an existing folder.
pub fn check_fit_output(path: &Path) -> Result<()> {
    if path.extension().and_then(|extension| extension.to_str()) != Some("toml") {
        bail!("-o {}: the model is a TOML file; name it .toml", path.display());
    }
    check_output_path(path, "-o")
}

/// A progress bar over `frames` views, to be moved by the views done.
pub fn view_progress(frames: usize) -> Result<ProgressBar> {
    counting_bar(frames as u64, "views")
}

/// Refuses a fit of `name` from only `bins` distance bins.
pub fn check_fit_bins(frames: usize, name: &str, bins: usize) -> Result<()> {
    if bins < MIN_FIT_BINS {
        bail!(
            "{frames} views gave {name} in only {bins} distance bins of {FIT_MIN_BIN_REPORTS} reports or more; \
             the fit needs {MIN_FIT_BINS}: render more views (--frames)"
        );
    }
    Ok(())
}

/// A deviation at the summary distances, times `scale`, as `a / b / c`.
pub fn deviation_summary(deviation: &DistanceDeviation, scale: f64) -> String {
    SUMMARY_DISTANCES.map(|distance| format!("{:.3}", deviation.at(distance) * scale)).join(" / ")
}
