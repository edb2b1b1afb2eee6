//! One robot's cycle, composed from the crates below it: [`Sensors`] in (the time, a camera frame or
//! modelled percepts, what the motion system reports, team messages, the referee) and [`Actions`]
//! out (a motion request, head angles, a team message at 2 Hz). Inside: vision and visual sonar,
//! PCBL, the world model and a [`Behaviour`]; the baseline team's is [`Chaser`].

mod actions;
mod agent;
mod behaviour;
mod chaser;
mod head_control;
mod head_scan;
mod parameters;
mod percept_landmarks;
mod robot_odometry;
mod script_latch;
mod sensors;
mod team_packet;
mod vision_pipeline;

pub use actions::{Actions, TeamMessage};
pub use agent::{Agent, AgentSetup};
pub use behaviour::{Behaviour, Decision, Look, MotionIntent, PlayerIdentity, Situation};
pub use chaser::{Chaser, ChaserParameters};
pub use head_control::HeadControl;
pub use head_scan::HeadScan;
pub use parameters::AgentParameters;
pub use percept_landmarks::PerceptLandmarks;
pub use robot_odometry::{neck_ahead_of_body_centre, robot_odometry};
pub use script_latch::ScriptLatch;
pub use sensors::{CameraInput, GameState, Sensors};
pub use team_packet::PacketContext;
pub use vision_pipeline::VisionPipeline;
