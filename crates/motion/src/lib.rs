//! Motion for the ERS-210, after section 5 of the CMPack'02 report: closed-form leg inverse
//! kinematics with forward kinematics beside it, the 51-parameter walk engine with Hermite air
//! paths and foot placement, keyframe motion scripts and the motion state machine.

mod air_path;
mod body_posture;
mod body_velocity;
mod catch;
mod fast_atan2;
mod foot_placement;
mod gait_blend;
mod hermite;
mod ik_error;
mod joint_range;
mod leg_angles;
mod leg_cycle;
mod leg_kinematics;
mod motion_frame;
mod motion_script;
mod motion_settings;
mod motion_state_machine;
mod strike;
mod trace;
mod trace_summary;
mod trig_equation;
mod walk_engine;
mod walk_parameters;
mod walk_settings;
mod workspace_samples;

pub use air_path::AirPath;
pub use body_posture::{BodyPosture, paws_in_ground};
pub use body_velocity::BodyVelocity;
pub use catch::Catch;
pub use foot_placement::{PlacementInputs, SetDownTarget, set_down_target};
pub use gait_blend::{GaitBlend, GaitSet};
pub use hermite::{HermiteSegment, smooth_step};
pub use ik_error::{IkError, UnreachableReason};
pub use leg_angles::{BodyLegAngles, LegAngles};
pub use leg_cycle::{LegCycle, LegStepInputs, phase_crossed};
pub use leg_kinematics::LegKinematics;
pub use motion_frame::{HeadAngles, MotionFrame};
pub use motion_script::{BuiltinScript, Keyframe, MotionScript};
pub use motion_settings::MotionSettings;
pub use motion_state_machine::{MotionRequest, MotionStateKind, MotionStateMachine};
pub use strike::{Strike, StrikingPart};
pub use trace::{TraceRecorder, TraceRow, csv_header};
pub use trace_summary::TraceSummary;
pub use trig_equation::{SinCosEquation, UnitAngle};
pub use walk_engine::WalkEngine;
pub use walk_parameters::{BuiltinGait, LegWalkParameters, WalkParameters};
pub use walk_settings::WalkSettings;
pub use workspace_samples::{IkWorkload, workspace_samples};
