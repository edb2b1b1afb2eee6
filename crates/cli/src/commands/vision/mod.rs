//! The vision's commands (`segment`, `learn`, `sonar`, `see`) and the options they share: the image
//! and its table, and the pose a frame was taken with.

mod camera_pose_args;
mod field_classes;
pub mod image_input;
pub mod instruction_set_args;
pub mod learn;
mod percepts_document;
pub mod see;
mod see_drawing;
pub mod segment;
pub mod sonar;
