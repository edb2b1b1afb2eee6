//! Reporting a run: the trace's figures on standard output and, when asked, the CSV trace.

use std::path::Path;

use anyhow::Result;
use cmpack_geometry::angle_difference;
use cmpack_motion::{BodyVelocity, TraceRecorder, TraceSummary};

use crate::output::{say, write_atomically};

/// Which figures a run is judged by.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RunKind {
    /// A walk: also the paws' slip on the ground and the time to reach the requested velocity
    /// (within the tolerance, m/s or rad/s per component, measured over `window` frames).
    Walk {
        /// The (limited) velocity asked for.
        requested: BodyVelocity,
        /// Match tolerance per component.
        tolerance: f64,
        /// The body's velocity is measured over this many frames (a gait cycle).
        window: usize,
    },
    /// A script, where paws are placed on purpose and the body does not travel.
    Script,
}

/// Prints the trace's figures and writes the CSV to `trace` if given.
pub fn report(recorder: &TraceRecorder, kind: RunKind, trace: Option<&Path>) -> Result<()> {
    let rows = recorder.rows();
    let (requested, tolerance, window) = match kind {
        RunKind::Walk { requested, tolerance, window } => (requested, tolerance, window),
        RunKind::Script => (BodyVelocity::ZERO, 0.0, 1),
    };
    let summary = TraceSummary::of(rows, requested, window, tolerance);
    say!("frames: {}", rows.len());
    if let Some(last) = rows.last() {
        let pose = last.body_to_ground;
        say!("final_body_pose: {:.4},{:.4},{:.4}", pose.x(), pose.y(), pose.theta());
        // The pose's heading is wrapped to -pi..pi; the turn is summed frame by frame.
        let turned: f64 = rows
            .windows(2)
            .map(|pair| angle_difference(pair[1].body_to_ground.theta(), pair[0].body_to_ground.theta()))
            .sum();
        say!("total_turn_rad: {}", fixed(turned, 4));
    }
    if let RunKind::Walk { .. } = kind {
        say!("max_stance_slip_m: {:.6}", summary.max_stance_slip);
        match summary.time_to_velocity {
            Some(time) => say!("time_to_velocity_s: {time:.3}"),
            None => say!("time_to_velocity_s: never"),
        }
    }
    say!("max_joint_change_per_frame_rad: {:.4}", summary.max_joint_change_per_frame);
    say!("min_paw_height_m: {}", fixed(summary.min_paw_height, 6));
    if let Some(path) = trace {
        write_atomically(path, recorder.to_csv().as_bytes())?;
        say!("trace: {}", path.display());
    }
    Ok(())
}

/// `value` with `decimals` places, a value that rounds to zero shown as 0 (never -0.000000).
fn fixed(value: f64, decimals: usize) -> String {
    let shown = format!("{value:.decimals$}");
    if shown.trim_start_matches('-').chars().all(|digit| digit == '0' || digit == '.') {
        format!("{:.decimals$}", 0.0)
    } else {
        shown
    }
}
