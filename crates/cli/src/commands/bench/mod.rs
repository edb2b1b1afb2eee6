//! `cmpack bench`: speed budgets measured in process on this machine.

use anyhow::Result;
use clap::Subcommand;

mod ik;
mod vision;

use ik::BenchIkArgs;
use vision::BenchVisionArgs;

/// What to measure.
#[derive(Debug, Subcommand)]
pub enum BenchTarget {
    /// The low-level vision pipeline, stage by stage, per frame.
    Vision(BenchVisionArgs),
    /// Closed-form leg IK solutions per second on one core (targets spread over each leg's
    /// workspace); build with --release for meaningful figures.
    Ik(BenchIkArgs),
}

impl BenchTarget {
    /// Runs the chosen benchmark and prints its figures.
    pub fn run(self) -> Result<()> {
        match self {
            BenchTarget::Vision(args) => args.run(),
            BenchTarget::Ik(args) => args.run(),
        }
    }
}
