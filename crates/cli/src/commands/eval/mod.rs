//! `cmpack eval`: measures parts of the system against the simulator's truth, one target each.

use anyhow::Result;
use clap::Subcommand;

pub mod localization;
mod localization_plot;
mod localization_table;
mod vision;

use localization::EvalLocalizationArgs;
use vision::EvalVisionArgs;

/// What to evaluate.
#[derive(Debug, Subcommand)]
pub enum EvalTarget {
    /// The high-level vision over random rendered game views: detection, false reports and errors per object.
    Vision(EvalVisionArgs),
    /// PCBL and the particle filter on a walking robot that slips and is carried off: errors,
    /// convergence from an unknown start, recovery after each kidnap, cost of an update.
    Localization(EvalLocalizationArgs),
}

impl EvalTarget {
    /// Runs the chosen evaluation.
    pub fn run(self) -> Result<()> {
        match self {
            EvalTarget::Vision(arguments) => arguments.run(),
            EvalTarget::Localization(arguments) => arguments.run(),
        }
    }
}
