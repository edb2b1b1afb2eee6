//! `cmpack walk`: the walk engine at a requested velocity for a while.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use cmpack_motion::{BodyVelocity, TraceRecorder};

use super::leg_arguments::parse_triple;
use super::trace_output::{RunKind, report};
use super::walk_setup::WalkSetupArgs;
use crate::output::{check_output_paths, say};
use crate::values::number_above;

/// How close (m/s or rad/s per component) the body's velocity must come to the request to count
/// as reached.
const VELOCITY_TOLERANCE: f64 = 0.005;
/// The longest walk, seconds (an hour is 450,000 frames; the trace is kept in memory).
const MAX_SECONDS: f64 = 3600.0;

/// Arguments of `cmpack walk`.
#[derive(Debug, Args)]
pub struct WalkArgs {
    /// Requested velocity VX,VY,W: forward and left (m/s), turn (rad/s).
    #[arg(long, value_parser = parse_triple, allow_hyphen_values = true)]
    velocity: [f64; 3],
    /// Simulated time to walk, seconds (more than 0, at most 3600).
    #[arg(long, allow_hyphen_values = true, value_parser = number_above(0.0, MAX_SECONDS))]
    seconds: f64,
    /// Write a CSV row per 8 ms frame here.
    #[arg(long)]
    trace: Option<PathBuf>,
    #[command(flatten)]
    setup: WalkSetupArgs,
}

/// Walks, prints the figures and writes the trace.
pub fn run(args: WalkArgs) -> Result<()> {
    check_output_paths(&[(args.trace.as_deref(), "--trace")])?;
    let mut engine = args.setup.engine()?;
    let [forward, sideways, turn] = args.velocity;
    engine.request(BodyVelocity::new(forward, sideways, turn));
    let requested = engine.requested_velocity();
    if requested != BodyVelocity::new(forward, sideways, turn) {
        say!("velocity_limited_to: {:.4},{:.4},{:.4}", requested.forward, requested.sideways, requested.turn);
    }
    let mut recorder = TraceRecorder::new(engine.kinematics().clone());
    let frames = (args.seconds / engine.settings().frame_period).round() as usize;
    let mut unreachable = 0;
    for _ in 0..frames {
        let frame = engine.step();
        for error in frame.unreachable.iter().flatten() {
            if unreachable == 0 {
                eprintln!("warning: at {:.3} s: {error}; the leg keeps its angles", frame.time);
            }
            unreachable += 1;
        }
        recorder.record(&frame);
    }
    say!("unreachable_leg_frames: {unreachable}");
    let reached = engine.velocity();
    say!("final_velocity: {:.4},{:.4},{:.4}", reached.forward, reached.sideways, reached.turn);
    // The body sways and bounces within a gait cycle: its velocity is measured over whole cycles.
    let cycle = (engine.parameters().period / engine.settings().frame_period).round().max(1.0) as usize;
    report(&recorder, RunKind::Walk { requested, tolerance: VELOCITY_TOLERANCE, window: cycle }, args.trace.as_deref())
}
