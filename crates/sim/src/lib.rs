//! The cmpack simulator. So far: the camera renderer, which draws what a robot's camera sees on the
//! field, with its truth, for testing every layer above the pixels without a robot.

pub mod render;
