//! The subcommands, one file each.

mod render;

use anyhow::Result;
use clap::Subcommand;

/// What `cmpack` can do.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render a robot's camera view of the field, with labels and truth.
    Render(render::RenderArgs),
}

impl Command {
    /// Runs the chosen subcommand.
    pub fn run(self) -> Result<()> {
        match self {
            Command::Render(arguments) => arguments.run(),
        }
    }
}
