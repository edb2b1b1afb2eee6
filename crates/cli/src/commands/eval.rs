//! `cmpack eval`: measures parts of the system against the simulator's truth, one target each.

use anyhow::Result;
use clap::Subcommand;

use super::eval_vision::EvalVisionArgs;

/// What to evaluate.
#[derive(Debug, Subcommand)]
pub enum EvalTarget {
    /// The high-level vision over random rendered game views: detection, false reports and errors per object.
    Vision(EvalVisionArgs),
}

impl EvalTarget {
    /// Runs the chosen evaluation.
    pub fn run(self) -> Result<()> {
        match self {
            EvalTarget::Vision(arguments) => arguments.run(),
        }
    }
}
