//! One robot's cycle, composed from the crates below it: [`Sensors`] in (the time, a camera frame or
//! modelled percepts, what the motion system reports, team messages, the referee) and [`Actions`]
//! out (a motion request, head angles, a team packet at 2 Hz). Inside: vision and visual sonar,
//! PCBL, the world model and a [`Behaviour`](cmpack_behavior::Behaviour) of `cmpack-behavior`.

mod actions;
mod agent;
mod head_control;
mod head_scan;
mod parameters;
mod percept_landmarks;
mod robot_odometry;
mod script_latch;
mod sensors;
mod vision_pipeline;

pub use actions::Actions;
pub use agent::{Agent, AgentSetup};
pub use head_control::HeadControl;
pub use head_scan::HeadScan;
pub use parameters::AgentParameters;
pub use percept_landmarks::PerceptLandmarks;
pub use robot_odometry::{neck_ahead_of_body_centre, robot_odometry};
pub use script_latch::ScriptLatch;
pub use sensors::{CameraInput, Sensors};
pub use vision_pipeline::VisionPipeline;
