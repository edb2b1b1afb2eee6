//! The subcommands, one file each.

mod bench;
mod bench_ik;
mod bench_vision;
mod body_argument;
mod camera_pose_args;
mod eval;
mod eval_localization;
mod eval_localization_plot;
mod eval_localization_summary;
mod eval_scoring;
mod eval_tally;
mod eval_vision;
mod fit;
mod fit_observations;
mod fit_perception;
mod fk;
mod ik;
mod learn;
mod leg_arguments;
mod localization_setup;
mod localize;
mod motion;
mod observation_log;
mod percepts_document;
mod play_match;
mod plot;
mod plot_gait;
mod plot_localization;
mod plot_radial;
mod render;
mod see;
mod see_drawing;
mod segment;
mod sonar;
mod trace_output;
mod vision_input;
mod walk;
mod walk_setup;

use anyhow::Result;
use clap::Subcommand;

/// What `cmpack` can do.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Segments an image with a CMVision threshold table (colour map, runs, regions).
    Segment(segment::SegmentArgs),
    /// Learns a threshold table from labelled images.
    Learn(learn::LearnArgs),
    /// Renders a robot's camera view of the field, with labels and truth.
    Render(render::RenderArgs),
    /// Leg inverse kinematics: the joint angles that put a paw at a target (body frame, metres, radians).
    Ik(ik::IkArgs),
    /// Leg forward kinematics: where a paw is for given joint angles (body frame, metres, radians).
    Fk(fk::FkArgs),
    /// Runs the walk engine at a requested velocity and reports (or traces) what the legs do.
    Walk(walk::WalkArgs),
    /// Plays a motion script (kick, get-up) through the motion state machine.
    Motion(motion::MotionArgs),
    /// Draws a figure.
    #[command(subcommand)]
    Plot(plot::PlotKind),
    /// Measures a speed budget in process.
    #[command(subcommand)]
    Bench(bench::BenchTarget),
    /// Runs the visual sonar on an image: scan lines, and per line the objects found and their distances.
    Sonar(sonar::SonarArgs),
    /// Finds the ball, markers, goals and robots in one frame, located in the robot frame.
    See(see::SeeArgs),
    /// Localizes from a log of odometry and landmark observations (PCBL or the particle filter).
    ///
    /// Frames: the field's origin is the centre spot, +x towards the attacked (yellow) goal, +y to
    /// the left; the robot's origin is the ground under its neck, +x where it faces. Angles are
    /// radians, counter-clockwise positive. The landmarks are the markers attacked-left,
    /// attacked-right, halfway-left, halfway-right, defended-left and defended-right (left is +y),
    /// and the goal posts attacked-goal-left-edge, attacked-goal-right-edge, defended-goal-left-edge
    /// and defended-goal-right-edge (left and right as seen from the field, looking into the goal).
    Localize(localize::LocalizeArgs),
    /// Measures parts of the system against the simulator's truth.
    #[command(subcommand)]
    Eval(eval::EvalTarget),
    /// Fits models to what the system measures.
    #[command(subcommand)]
    Fit(fit::FitTarget),
    /// Plays a match of the baseline chasers in the simulator, every robot running the whole stack.
    Match(play_match::MatchArgs),
}

impl Command {
    /// Runs the chosen subcommand.
    pub fn run(self) -> Result<()> {
        match self {
            Command::Segment(args) => args.run(),
            Command::Learn(args) => args.run(),
            Command::Render(args) => args.run(),
            Command::Ik(args) => ik::run(args),
            Command::Fk(args) => fk::run(args),
            Command::Walk(args) => walk::run(args),
            Command::Motion(args) => motion::run(args),
            Command::Plot(kind) => kind.run(),
            Command::Bench(target) => target.run(),
            Command::Sonar(arguments) => arguments.run(),
            Command::See(arguments) => arguments.run(),
            Command::Localize(arguments) => arguments.run(),
            Command::Eval(target) => target.run(),
            Command::Fit(target) => target.run(),
            Command::Match(arguments) => arguments.run(),
        }
    }
}
