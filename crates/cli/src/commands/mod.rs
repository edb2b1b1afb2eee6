//! The subcommands, one folder per family: `vision` (segment, learn, sonar, see), `motion` (ik, fk,
//! walk, motion), `localization` (localize) and `simulator` (render, match, replay, view, tournament), and a folder for each
//! group of subcommands (`plot`, `bench`, `eval`, `fit`), and `completions` for the shells.

mod bench;
mod completions;
mod eval;
mod fit;
mod localization;
mod motion;
mod plot;
mod simulator;
mod vision;

use anyhow::Result;
use clap::Subcommand;

/// What `cmpack` can do.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Segments an image with a CMVision threshold table (colour map, runs, regions).
    Segment(vision::segment::SegmentArgs),
    /// Learns a threshold table from labelled images.
    Learn(vision::learn::LearnArgs),
    /// Renders a robot's camera view of the field, with labels and truth.
    Render(simulator::render::RenderArgs),
    /// Leg inverse kinematics: the joint angles that put a paw at a target (body frame, metres, radians).
    Ik(motion::ik::IkArgs),
    /// Leg forward kinematics: where a paw is for given joint angles (body frame, metres, radians).
    Fk(motion::fk::FkArgs),
    /// Runs the walk engine at a requested velocity and reports (or traces) what the legs do.
    Walk(motion::walk::WalkArgs),
    /// Plays a motion script (kick, get-up) through the motion state machine.
    Motion(motion::script::MotionArgs),
    /// Draws a figure.
    #[command(subcommand)]
    Plot(plot::PlotKind),
    /// Measures a speed budget in process.
    #[command(subcommand)]
    Bench(bench::BenchTarget),
    /// Runs the visual sonar on an image: scan lines, and per line the objects found and their distances.
    Sonar(vision::sonar::SonarArgs),
    /// Finds the ball, markers, goals and robots in one frame, located in the robot frame.
    See(vision::see::SeeArgs),
    /// Localizes from a log of odometry and landmark observations (PCBL or the particle filter).
    ///
    /// Frames: the field's origin is the centre spot, +x towards the attacked (yellow) goal, +y to
    /// the left; the robot's origin is the ground under its neck, +x where it faces. Angles are
    /// radians, counter-clockwise positive. The landmarks are the markers attacked-left,
    /// attacked-right, halfway-left, halfway-right, defended-left and defended-right (left is +y),
    /// and the goal posts attacked-goal-left-edge, attacked-goal-right-edge, defended-goal-left-edge
    /// and defended-goal-right-edge (left and right as seen from the field, looking into the goal).
    Localize(localization::localize::LocalizeArgs),
    /// Measures parts of the system against the simulator's truth.
    #[command(subcommand)]
    Eval(eval::EvalTarget),
    /// Fits models to what the system measures.
    #[command(subcommand)]
    Fit(fit::FitTarget),
    /// Plays a match in the simulator (the CMPack team against the chasers unless told), every
    /// robot running the whole stack.
    Match(simulator::play_match::MatchArgs),
    /// Plays many matches of one pairing in parallel and sums them up (or merges shards).
    Tournament(simulator::tournament::TournamentArgs),
    /// Reads a match's replay: a summary, or JSON lines for other tools.
    #[command(subcommand)]
    Replay(simulator::replay::ReplayCommand),
    /// Writes a match's replay as one self-contained HTML page that plays it in a browser, offline.
    View(simulator::view::ViewArgs),
    /// Writes the completion script of a shell (bash, zsh, fish, elvish, powershell) to standard output.
    Completions(completions::CompletionsArgs),
}

impl Command {
    /// Runs the chosen subcommand.
    pub fn run(self) -> Result<()> {
        match self {
            Command::Segment(args) => args.run(),
            Command::Learn(args) => args.run(),
            Command::Render(args) => args.run(),
            Command::Ik(args) => motion::ik::run(args),
            Command::Fk(args) => motion::fk::run(args),
            Command::Walk(args) => motion::walk::run(args),
            Command::Motion(args) => motion::script::run(args),
            Command::Plot(kind) => kind.run(),
            Command::Bench(target) => target.run(),
            Command::Sonar(arguments) => arguments.run(),
            Command::See(arguments) => arguments.run(),
            Command::Localize(arguments) => arguments.run(),
            Command::Eval(target) => target.run(),
            Command::Fit(target) => target.run(),
            Command::Match(arguments) => arguments.run(),
            Command::Tournament(arguments) => arguments.run(),
            Command::Replay(command) => command.run(),
            Command::View(arguments) => arguments.run(),
            Command::Completions(arguments) => arguments.run(),
        }
    }
}
