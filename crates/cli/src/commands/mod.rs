//! The subcommands, one file each.

mod bench;
mod bench_vision;
mod eval;
mod eval_scenes;
mod eval_scoring;
mod eval_tally;
mod eval_vision;
mod percepts_document;
mod render;
mod see;
mod see_drawing;
mod segment;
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
    /// Measures parts of the system against the simulator's truth.
    #[command(subcommand)]
    Eval(eval::EvalTarget),
    /// Finds the ball, markers, goals and robots in one frame, located in the robot frame.
    See(see::SeeArgs),
}

impl Command {
    /// Runs the chosen subcommand.
    pub fn run(self) -> Result<()> {
        match self {
            Command::Segment(args) => args.run(),
            Command::Bench(target) => target.run(),
            Command::Render(arguments) => arguments.run(),
            Command::See(arguments) => arguments.run(),
            Command::Eval(target) => target.run(),
        }
    }
}
