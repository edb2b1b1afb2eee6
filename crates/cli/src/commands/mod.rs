//! The subcommands, one file each.

mod bench;
mod body_argument;
mod fk;
mod ik;
mod leg_arguments;
mod motion;
mod plot;
mod plot_gait;
mod trace_output;
mod walk;
mod walk_setup;

use anyhow::Result;
use clap::Subcommand;

/// What `cmpack` can do.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Leg inverse kinematics: the joint angles that put a paw at a target (body frame, metres, radians).
    Ik(ik::IkArgs),
    /// Leg forward kinematics: where a paw is for given joint angles (body frame, metres, radians).
    Fk(fk::FkArgs),
    /// Run the walk engine at a requested velocity and report (or trace) what the legs do.
    Walk(walk::WalkArgs),
    /// Play a motion script (kick, get-up) through the motion state machine.
    Motion(motion::MotionArgs),
    /// Draw a figure.
    #[command(subcommand)]
    Plot(plot::PlotKind),
    /// Measure a speed budget.
    #[command(subcommand)]
    Bench(bench::BenchTarget),
}

impl Command {
    /// Runs the chosen subcommand.
    pub fn run(self) -> Result<()> {
        match self {
            Command::Ik(args) => ik::run(args),
            Command::Fk(args) => fk::run(args),
            Command::Walk(args) => walk::run(args),
            Command::Motion(args) => motion::run(args),
            Command::Plot(kind) => kind.run(),
            Command::Bench(target) => target.run(),
        }
    }
}
