//! `cmpack fit`: fits models to what the system measures, one target each.

use anyhow::Result;
use clap::Subcommand;

mod observations;

use observations::FitObservationsArgs;

/// What to fit.
#[derive(Debug, Subcommand)]
pub enum FitTarget {
    /// The observation model of localization (landmark range and bearing deviations, detection
    /// rates) from the whole vision on rendered views.
    Observations(FitObservationsArgs),
}

impl FitTarget {
    /// Runs the chosen fit.
    pub fn run(self) -> Result<()> {
        match self {
            FitTarget::Observations(arguments) => arguments.run(),
        }
    }
}
