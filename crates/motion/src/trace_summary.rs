//! The figures a walk trace is judged by: how far a paw on the ground slips, how soon the body
//! reaches the requested velocity, how fast the joints move and how low the paws go.

use crate::body_velocity::BodyVelocity;
use crate::trace::TraceRow;

/// What a trace shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceSummary {
    /// Largest distance a paw moved from its set-down point while on the ground, metres.
    pub max_stance_slip: f64,
    /// First time from which the body's velocity (averaged over the window) stays within the
    /// tolerance of the request, seconds; `None` when it never does.
    pub time_to_velocity: Option<f64>,
    /// Largest change of any joint angle between consecutive frames, radians.
    pub max_joint_change_per_frame: f64,
    /// Lowest paw height above the ground, metres.
    pub min_paw_height: f64,
}

impl TraceSummary {
    /// Summarises `rows`; the body's velocity is measured over `window` frames and matches the
    /// request when each component is within `tolerance` (m/s or rad/s) of it.
    pub fn of(rows: &[TraceRow], requested: BodyVelocity, window: usize, tolerance: f64) -> TraceSummary {
        TraceSummary {
            max_stance_slip: max_stance_slip(rows),
            time_to_velocity: time_to_velocity(rows, requested, window.max(1), tolerance),
            max_joint_change_per_frame: rows
                .windows(2)
                .flat_map(|pair| {
                    (0..4).flat_map(move |leg| {
                        let (before, after) = (pair[0].leg_angles[leg].to_array(), pair[1].leg_angles[leg].to_array());
                        (0..3).map(move |joint| (after[joint] - before[joint]).abs())
                    })
                })
                .fold(0.0, f64::max),
            min_paw_height: rows
                .iter()
                .flat_map(|row| row.paws_in_ground.map(|paw| paw.z))
                .fold(f64::INFINITY, f64::min),
        }
    }
}

fn max_stance_slip(rows: &[TraceRow]) -> f64 {
    let mut worst: f64 = 0.0;
    for leg in 0..4 {
        let mut set_down = None;
        for row in rows {
            if row.legs_in_air[leg] {
                set_down = None;
            } else {
                let start = *set_down.get_or_insert(row.paws_in_ground[leg]);
                worst = worst.max((row.paws_in_ground[leg] - start).norm());
            }
        }
    }
    worst
}

fn time_to_velocity(rows: &[TraceRow], requested: BodyVelocity, window: usize, tolerance: f64) -> Option<f64> {
    let mut reached = None;
    for index in window..rows.len() {
        let (start, end) = (rows[index - window].body_to_ground, rows[index].body_to_ground);
        let duration = rows[index].time - rows[index - window].time;
        let moved = start.inverse() * end;
        let matches = (moved.x() / duration - requested.forward).abs() <= tolerance
            && (moved.y() / duration - requested.sideways).abs() <= tolerance
            && (moved.theta() / duration - requested.turn).abs() <= tolerance;
        match (matches, reached) {
            (true, None) => reached = Some(rows[index].time),
            (false, _) => reached = None,
            (true, Some(_)) => {}
        }
    }
    reached
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::{Isometry2, Point3};

    use crate::leg_angles::LegAngles;

    /// Rows of a body moving forward at 0.1 m/s from 0.1 s on, whose first paw slides 3 mm
    /// while down and whose second paw dips 1 mm under the ground.
    fn rows() -> Vec<TraceRow> {
        (0..50)
            .map(|frame| {
                let time = 0.008 * f64::from(frame);
                let moving = (time - 0.1).max(0.0);
                let mut paws = [Point3::new(0.1, 0.07, 0.0); 4];
                paws[0].inner.x += 0.003 * f64::from(frame.min(10)) / 10.0;
                paws[1].inner.z = if frame == 20 { -0.001 } else { 0.0 };
                let mut angles = [LegAngles::default(); 4];
                angles[2].knee = if frame >= 30 { 0.05 } else { 0.0 };
                TraceRow {
                    time,
                    leg_angles: angles,
                    paws_in_ground: paws,
                    legs_in_air: [false; 4],
                    body_to_ground: Isometry2::new(0.1 * moving, 0.0, 0.0),
                }
            })
            .collect()
    }

    #[test]
    fn the_figures_catch_slip_a_paw_underground_a_joint_jump_and_the_time_to_speed() {
        let summary = TraceSummary::of(&rows(), BodyVelocity::new(0.1, 0.0, 0.0), 1, 1e-6);
        assert!((summary.max_stance_slip - 0.003).abs() < 1e-12, "{summary:?}");
        assert!((summary.min_paw_height + 0.001).abs() < 1e-12, "{summary:?}");
        assert!((summary.max_joint_change_per_frame - 0.05).abs() < 1e-12, "{summary:?}");
        let reached = summary.time_to_velocity.unwrap();
        assert!((reached - 0.112).abs() < 1e-9, "{summary:?}");
    }

    #[test]
    fn a_lift_off_starts_a_new_stance() {
        let mut rows = rows();
        rows[5].legs_in_air[0] = true;
        let summary = TraceSummary::of(&rows, BodyVelocity::ZERO, 1, 1e-6);
        assert!((summary.max_stance_slip - 0.0012).abs() < 1e-12, "{summary:?}");
    }
}
