//! Motion for the ERS-210, after section 5 of the CMPack'02 report: closed-form leg inverse
//! kinematics with forward kinematics beside it.

mod fast_atan2;
mod ik_error;
mod joint_range;
mod leg_angles;
mod leg_kinematics;
mod trig_equation;
mod workspace_samples;

pub use ik_error::{IkError, UnreachableReason};
pub use leg_angles::{BodyLegAngles, LegAngles, leg_index};
pub use leg_kinematics::LegKinematics;
pub use trig_equation::{SinCosEquation, UnitAngle};
pub use workspace_samples::workspace_samples;
