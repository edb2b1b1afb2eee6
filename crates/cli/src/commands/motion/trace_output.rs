//! Reporting a run: the trace's figures on standard output and, when asked, the CSV trace.

use std::path::Path;

use anyhow::Result;
use cmpack_motion::{BodyVelocity, TraceRecorder, TraceSummary};

use crate::output::write_atomically;

/// Which figures a run is judged by.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RunKind {
    /// A walk: also the paws' slip on the ground and the time to reach the requested velocity
    /// (within the tolerance, m/s or rad/s per component).
    Walk {
        /// The (limited) velocity asked for.
        requested: BodyVelocity,
        /// Match tolerance per component.
        tolerance: f64,
    },
    /// A script, where paws are placed on purpose and the body does not travel.
    Script,
}

/// Prints the trace's figures and writes the CSV to `trace` if given.
pub fn report(recorder: &TraceRecorder, kind: RunKind, trace: Option<&Path>) -> Result<()> {
    let rows = recorder.rows();
    let (requested, tolerance) = match kind {
        RunKind::Walk { requested, tolerance } => (requested, tolerance),
        RunKind::Script => (BodyVelocity::ZERO, 0.0),
    };
    let summary = TraceSummary::of(rows, requested, 1, tolerance);
    println!("frames: {}", rows.len());
    if let Some(last) = rows.last() {
        let pose = last.body_to_ground;
        println!("final_body_pose: {:.4},{:.4},{:.4}", pose.x(), pose.y(), pose.theta());
    }
    if let RunKind::Walk { .. } = kind {
        println!("max_stance_slip_m: {:.6}", summary.max_stance_slip);
        match summary.time_to_velocity {
            Some(time) => println!("time_to_velocity_s: {time:.3}"),
            None => println!("time_to_velocity_s: never"),
        }
    }
    println!("max_joint_change_per_frame_rad: {:.4}", summary.max_joint_change_per_frame);
    println!("min_paw_height_m: {:.6}", summary.min_paw_height);
    if let Some(path) = trace {
        write_atomically(path, recorder.to_csv().as_bytes())?;
        println!("trace: {}", path.display());
    }
    Ok(())
}
