//! A run's trace: per frame the joint angles, each paw in a fixed ground frame (by forward
//! kinematics from the output angles and the body's integrated pose, height and pitch), the legs'
//! states and the body's pose; written as the CSV of `cmpack walk --trace`.

use std::fmt::Write;

use cmpack_aibo::{Leg, LegJoint};
use cmpack_geometry::frames::{Body, Ground};
use cmpack_geometry::{Isometry2, Point3};

use crate::body_posture::paws_in_ground;
use crate::leg_angles::BodyLegAngles;
use crate::leg_kinematics::LegKinematics;
use crate::motion_frame::MotionFrame;

/// One frame of a trace.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceRow {
    /// Simulation time, seconds.
    pub time: f64,
    /// The 12 joint angles, radians.
    pub leg_angles: BodyLegAngles,
    /// Each paw in the ground frame, metres.
    pub paws_in_ground: [Point3<Ground>; 4],
    /// Which legs are in the air.
    pub legs_in_air: [bool; 4],
    /// The body's level frame (ground under the body centre) in the ground frame.
    pub body_to_ground: Isometry2<Body, Ground>,
}

/// Builds a trace frame by frame, integrating odometry into the body's pose.
#[derive(Debug, Clone)]
pub struct TraceRecorder {
    kinematics: [LegKinematics; 4],
    body_to_ground: Isometry2<Body, Ground>,
    rows: Vec<TraceRow>,
}

impl TraceRecorder {
    /// An empty trace with the body at the ground frame's origin.
    pub fn new(kinematics: [LegKinematics; 4]) -> Self {
        Self { kinematics, body_to_ground: Isometry2::identity(), rows: Vec::new() }
    }

    /// Adds a frame.
    pub fn record(&mut self, frame: &MotionFrame) {
        self.body_to_ground = self.body_to_ground * frame.odometry;
        self.rows.push(TraceRow {
            time: frame.time,
            leg_angles: frame.leg_angles,
            paws_in_ground: paws_in_ground(&self.kinematics, &frame.leg_angles, self.body_to_ground, frame.posture),
            legs_in_air: frame.legs_in_air,
            body_to_ground: self.body_to_ground,
        });
    }

    /// The frames so far.
    pub fn rows(&self) -> &[TraceRow] {
        &self.rows
    }

    /// The CSV: a header, then a row per frame.
    pub fn to_csv(&self) -> String {
        let mut csv = csv_header();
        for row in &self.rows {
            write!(csv, "{:.3}", row.time).ok();
            for angles in &row.leg_angles {
                for value in angles.to_array() {
                    write!(csv, ",{value:.6}").ok();
                }
            }
            for paw in &row.paws_in_ground {
                write!(csv, ",{:.6},{:.6},{:.6}", paw.x, paw.y, paw.z).ok();
            }
            for in_air in row.legs_in_air {
                write!(csv, ",{}", u8::from(in_air)).ok();
            }
            let pose = row.body_to_ground;
            writeln!(csv, ",{:.6},{:.6},{:.6}", pose.x(), pose.y(), pose.theta()).ok();
        }
        csv
    }
}

/// The trace's column names, comma-separated, with a line end.
pub fn csv_header() -> String {
    let mut columns = vec!["t".to_owned()];
    for leg in Leg::ALL {
        columns.extend(LegJoint::ALL.map(|joint| format!("{}_{}", leg.name(), joint.name())));
    }
    for leg in Leg::ALL {
        columns.extend(["x", "y", "z"].map(|axis| format!("{}_{axis}", leg.name())));
    }
    columns.extend(Leg::ALL.map(|leg| format!("{}_air", leg.name())));
    columns.extend(["body_x", "body_y", "body_theta"].map(str::to_owned));
    columns.join(",") + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_names_the_issue_columns_in_order() {
        let header = csv_header();
        assert!(header.starts_with("t,lf_rotator,lf_shoulder,lf_knee,rf_rotator"), "{header}");
        assert!(header.contains(",rh_knee,lf_x,lf_y,lf_z,rf_x,"), "{header}");
        assert!(header.ends_with(",rh_z,lf_air,rf_air,lh_air,rh_air,body_x,body_y,body_theta\n"), "{header}");
        assert_eq!(header.split(',').count(), 1 + 12 + 12 + 4 + 3);
    }
}
