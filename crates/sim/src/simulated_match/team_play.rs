//! Which team's play a side fields: the CMPack team or the baseline chasers.

use cmpack_behavior::team_play::CmpackPlayer;
use cmpack_behavior::{Behaviour, Chaser};

use crate::simulated_match::MatchSetup;

/// A team's play.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TeamPlay {
    /// The CMPack team: roles by bids, the primary attacker, the supporters on their potential
    /// fields, the goalie.
    Cmpack,
    /// The baseline: every field player walks to the ball and kicks it at the goal; the goalie
    /// keeps its line.
    Chasers,
}

impl TeamPlay {
    /// `cmpack` or `chasers`.
    pub fn name(self) -> &'static str {
        match self {
            TeamPlay::Cmpack => "cmpack",
            TeamPlay::Chasers => "chasers",
        }
    }

    /// One robot's behaviour in this play, with `setup`'s constants.
    pub fn behaviour(self, setup: &MatchSetup) -> Box<dyn Behaviour> {
        match self {
            TeamPlay::Cmpack => Box::new(CmpackPlayer::new(setup.team_play, setup.potential)),
            TeamPlay::Chasers => Box::new(Chaser::new(setup.chaser)),
        }
    }
}
