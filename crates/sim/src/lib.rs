//! The cmpack simulator. So far: the camera renderer, which draws what a robot's camera sees on the
//! field, with its truth, for testing every layer above the pixels without a robot; random,
//! plausible game views to render; perception (the landmarks, the ball and the robots truly in view,
//! robots hiding what is behind them, modelled percepts and the fits of their noise); how a walking
//! body slips; the corridor walk of the radial model; and the evaluations of the localization and
//! of the vision.

pub mod corridor_walk;
pub mod localization_eval;
mod network;
pub mod perception;
pub mod physics;
mod random_scene;
mod random_streams;
pub mod referee;
pub mod render;
pub mod replay;
mod sim_error;
pub mod simulated_match;
mod simulated_robot;
pub mod tournament;
pub mod vision_eval;
mod walk_slip;

pub use network::{Network, NetworkParameters};
pub use random_scene::random_scene;
pub use random_streams::random_stream;
pub use sim_error::SimError;
pub use simulated_robot::{RobotStep, SimulatedRobot, StrikeContact};
pub use walk_slip::{SlippingBody, WalkSlip};
