//! `cmpack plot`: pictures of what parts of the system do, one subcommand each.

use anyhow::Result;
use clap::Subcommand;

use super::plot_radial::RadialPlotArgs;

/// What to plot.
#[derive(Debug, Subcommand)]
pub enum PlotKind {
    /// The radial model a robot builds walking between two walls with its head scanning.
    Radial(RadialPlotArgs),
}

impl PlotKind {
    /// Makes the chosen plot.
    pub fn run(self) -> Result<()> {
        match self {
            PlotKind::Radial(arguments) => arguments.run(),
        }
    }
}
