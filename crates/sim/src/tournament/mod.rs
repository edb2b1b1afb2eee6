//! Tournaments: many matches of one pairing, each from its own seed, played in parallel; each
//! match's outcome (the score, the penalties, the share of playing time each role took), and the
//! summary over them (the mean goal difference with its 95% confidence interval, wins, draws,
//! losses, goals) from the home team's side. Matches can be split into shards played anywhere
//! and merged: the summary depends only on the set of outcomes.

mod outcome;
mod play;
mod summary;

pub use outcome::{MatchOutcome, RoleShares, TeamOutcome};
pub use play::{TournamentPlan, play_tournament};
pub use summary::{TournamentSummary, student_t_975};
