//! The subcommands, one file each.

mod bench;
mod bench_vision;
mod plot;
mod plot_radial;
mod render;
mod segment;
mod sonar;
mod vision_input;

use anyhow::Result;
use clap::Subcommand;

/// What `cmpack` can do.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Segments an image with a CMVision threshold table (colour map, runs, regions).
    Segment(segment::SegmentArgs),
    /// Times parts of the system in process.
    #[command(subcommand)]
    Bench(bench::BenchTarget),
    /// Render a robot's camera view of the field, with labels and truth.
    Render(render::RenderArgs),
    /// Draws pictures of what parts of the system do.
    #[command(subcommand)]
    Plot(plot::PlotKind),
    /// Runs the visual sonar on an image: scan lines, and per line the objects found and their distances.
    Sonar(sonar::SonarArgs),
}

impl Command {
    /// Runs the chosen subcommand.
    pub fn run(self) -> Result<()> {
        match self {
            Command::Segment(args) => args.run(),
            Command::Bench(target) => target.run(),
            Command::Render(arguments) => arguments.run(),
            Command::Sonar(arguments) => arguments.run(),
            Command::Plot(kind) => kind.run(),
        }
    }
}
