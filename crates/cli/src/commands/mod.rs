//! The subcommands, one file each.

mod bench;
mod bench_vision;
mod learn;
mod render;
mod segment;
mod vision_input;

use anyhow::Result;
use clap::Subcommand;

/// What `cmpack` can do.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Segments an image with a CMVision threshold table (colour map, runs, regions).
    Segment(segment::SegmentArgs),
    /// Learns a threshold table from labelled images.
    Learn(learn::LearnArgs),
    /// Times parts of the system in process.
    #[command(subcommand)]
    Bench(bench::BenchTarget),
    /// Render a robot's camera view of the field, with labels and truth.
    Render(render::RenderArgs),
}

impl Command {
    /// Runs the chosen subcommand.
    pub fn run(self) -> Result<()> {
        match self {
            Command::Segment(args) => args.run(),
            Command::Learn(args) => args.run(),
            Command::Bench(target) => target.run(),
            Command::Render(arguments) => arguments.run(),
        }
    }
}
