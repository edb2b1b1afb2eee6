//! A simulated walk between two white walls (`cmpack plot radial`): the robot walks by a commanded
//! motion with its head scanning from side to side; each camera frame is rendered, segmented with
//! the table shipped for rendered frames, and fed to the visual sonar; the radial model takes the
//! odometry (the commanded motion) and the sonar lines of every frame.

mod bin_runs;
mod error;
mod walk;

pub use bin_runs::bin_runs;
pub use error::CorridorWalkError;
pub use walk::{CorridorWalk, WalkResult};
