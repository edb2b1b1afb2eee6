//! The simulator's commands: `render` (one camera view) and `match` (a whole game).

pub mod play_match;
pub mod render;
