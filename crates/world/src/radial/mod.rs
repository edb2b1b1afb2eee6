//! The radial model: one entry per object kind and angle bin around the robot.

mod model;
mod motion_update;
mod parameters;
mod vision_update;

pub use model::{RadialEntry, RadialModel};
pub use motion_update::NonFiniteMotion;
pub use parameters::{RadialParameterError, RadialParameters};
