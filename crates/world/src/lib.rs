//! The robot's model of the world around it (the CMPack'02 report, section 3): the ball as one
//! Gaussian in field coordinates, teammates where they say they are, opponents matched sighting
//! to sighting, the goals in the robot's own frame, and the radial model of the visual sonar's
//! obstacles (section 1.4.2), moved with the robot's odometry and forgotten after a while.

mod ball;
mod goals;
mod opponents;
mod parameters;
mod radial;
mod sighting;
mod teammates;
mod world_model;

pub use ball::{BallBelief, BallModel, BallSource, SharedBall};
pub use goals::GoalPositions;
pub use opponents::{Opponents, TrackedOpponent};
pub use parameters::WorldParameters;
pub use radial::{NonFiniteMotion, RadialEntry, RadialModel, RadialParameterError, RadialParameters};
pub use sighting::sighting_in_field;
pub use teammates::{TeammateReport, Teammates};
pub use world_model::{SeenRobot, WorldModel};
