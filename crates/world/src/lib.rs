//! The robot's model of the world around it. So far the radial model of the CMPack'02 report
//! (section 1.4.2): what the visual sonar saw, kept by object kind and angle around the robot,
//! moved with the robot's odometry and forgotten after a while.

mod radial;

pub use radial::{NonFiniteMotion, RadialEntry, RadialModel, RadialParameterError, RadialParameters};
