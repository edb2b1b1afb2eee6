//! `cmpack bench`: in-process timings of the system's parts.

use anyhow::Result;
use clap::Subcommand;

use super::bench_vision::BenchVisionArgs;

/// What to time.
#[derive(Debug, Subcommand)]
pub enum BenchTarget {
    /// The low-level vision pipeline, stage by stage, per frame.
    Vision(BenchVisionArgs),
}

impl BenchTarget {
    /// Runs the chosen benchmark.
    pub fn run(self) -> Result<()> {
        match self {
            BenchTarget::Vision(args) => args.run(),
        }
    }
}
