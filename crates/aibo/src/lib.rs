//! The Sony ERS-210 as cmpack models it: the numbers of the design's section 4 (the ones CMU's own
//! kinematics files used), in SI units, loadable from a TOML file with these as built-in defaults.

mod body;
mod camera_chain;
mod camera_kind;
mod head_pose;
mod horizon;
mod intrinsics;
mod joint_limits;
mod leg;
mod ray;

pub use body::{Ers210Body, HeadGeometry, LegGeometry, LegVectors};
pub use camera_chain::{CameraModel, camera_to_robot};
pub use camera_kind::AiboCamera;
pub use head_pose::{BodyPosture, DEFAULT_STANCE_BODY_ANGLE, DEFAULT_STANCE_BODY_HEIGHT, HeadAngles, PostureError};
pub use horizon::HorizonLine;
pub use intrinsics::CameraIntrinsics;
pub use joint_limits::{JointLimit, JointLimitError};
pub use leg::{Leg, LegJoint};
pub use ray::Ray;
