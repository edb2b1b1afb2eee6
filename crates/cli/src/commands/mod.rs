//! The subcommands, one file each.

use anyhow::Result;
use clap::Subcommand;

/// What `cmpack` can do.
#[derive(Debug, Subcommand)]
pub enum Command {}

impl Command {
    /// Runs the chosen subcommand.
    pub fn run(self) -> Result<()> {
        match self {}
    }
}
