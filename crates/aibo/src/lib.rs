//! The Sony ERS-210 as cmpack models it: the numbers of the design's section 4 (the ones CMU's own
//! kinematics files used), in SI units, loadable from a TOML file with these as built-in defaults.

mod body;
mod joint_limits;
mod leg;

pub use body::{BodyFileError, Ers210Body, HeadGeometry, LegGeometry, LegVectors};
pub use joint_limits::{JointLimit, JointLimitError};
pub use leg::{Leg, LegJoint};
