//! The simulator's commands: `render` (one camera view), `match` (a whole game) and `replay`
//! (reading a game's replay).

pub mod play_match;
mod player_table;
pub mod render;
pub mod replay;
