//! The referee of a simulated match: the game's states over two halves, kick-offs, goals, the
//! rules watched in play and the penalties they bring, each call an event with its time.

mod event;
mod game;
mod kick_off;
mod parameters;
mod rules;

pub use event::{EventKind, PenaltyReason, RefereeEvent, TeamSide};
pub use game::{GOALIE, Referee, RefereeCommand, RobotOnField};
pub use kick_off::{kick_off_pose, return_pose};
pub use parameters::RefereeParameters;
pub use rules::{StuckBallWatch, in_own_penalty_area, scoring_team};
