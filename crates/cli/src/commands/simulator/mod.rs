//! The simulator's commands: `render` (one camera view), `match` (a whole game), `replay`
//! (reading a game's replay), `view` (a game's page to watch) and `tournament` (many games, summed up).

pub mod play_match;
mod player_table;
pub mod render;
pub mod replay;
pub mod tournament;
pub mod view;
