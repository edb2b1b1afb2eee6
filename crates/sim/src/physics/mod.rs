//! The simulator's physics: the field's walls and goal boxes, the ball and the robots' bodies, on
//! rapier2d.

mod field_physics;
mod field_walls;
mod parameters;

pub use field_physics::FieldPhysics;
pub use field_walls::wall_outline;
pub use parameters::PhysicsParameters;
