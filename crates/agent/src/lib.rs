//! One robot's cycle, composed from the crates below it. So far the steps from what the vision and
//! the walk report to what localization takes: the markers and goal edges seen, as named landmarks
//! with a range and a bearing, and the walk's odometry moved from the body centre to the robot frame.

mod percept_landmarks;
mod robot_odometry;

pub use percept_landmarks::PerceptLandmarks;
pub use robot_odometry::{neck_ahead_of_body_centre, robot_odometry};
