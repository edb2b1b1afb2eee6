//! The referee's game state, as every robot's software is told it.

/// The referee's game state (the league's states).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GameState {
    /// Before the match or a half: robots stand.
    Initial,
    /// Robots go to their kick-off places.
    Ready,
    /// Robots wait, placed, for the kick-off.
    Set,
    /// The game is on.
    Playing,
    /// The half or the match is over.
    Finished,
}
