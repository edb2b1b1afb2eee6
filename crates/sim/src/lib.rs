//! The cmpack simulator. So far: the camera renderer, which draws what a robot's camera sees on the
//! field, with its truth, for testing every layer above the pixels without a robot; and random,
//! plausible game views to render.

mod random_scene;
pub mod render;

pub use random_scene::random_scene;
