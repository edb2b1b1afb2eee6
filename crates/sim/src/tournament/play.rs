//! Playing a tournament, or one shard of it: the matches in parallel, each from its own seed.

use rayon::prelude::*;

use super::MatchOutcome;
use crate::SimError;
use crate::simulated_match::{MatchSetup, SimulatedMatch};

/// Which matches to play, and with what.
#[derive(Debug, Clone)]
pub struct TournamentPlan {
    /// Every match's setup but its seed.
    pub setup: MatchSetup,
    /// How many matches the whole tournament has.
    pub matches: u64,
    /// Match `i` is played with seed `first_seed + i`.
    pub first_seed: u64,
    /// This shard, from 1, of how many: shard `k` of `n` plays the matches whose index leaves
    /// `k - 1` when divided by `n`.
    pub shard: (u64, u64),
}

impl TournamentPlan {
    /// The indices of the matches this shard plays.
    pub fn indices(&self) -> Vec<u64> {
        let (shard, shards) = self.shard;
        (0..self.matches).filter(|index| shards > 0 && index % shards == shard.wrapping_sub(1)).collect()
    }
}

/// Plays the plan's matches in parallel (on the current rayon pool), telling `finished` of each
/// outcome as it comes; the outcomes in index order.
pub fn play_tournament(
    plan: &TournamentPlan,
    finished: impl Fn(&MatchOutcome) + Sync,
) -> Result<Vec<MatchOutcome>, SimError> {
    let half_minutes = plan.setup.referee.half_duration / 60.0;
    plan.indices()
        .into_par_iter()
        .map(|index| {
            let seed = plan.first_seed.wrapping_add(index);
            let mut game = SimulatedMatch::new(MatchSetup { seed, ..plan.setup.clone() })?;
            game.play(f64::INFINITY, |_| {})?;
            let outcome = MatchOutcome::of(index, seed, half_minutes, &game);
            finished(&outcome);
            Ok(outcome)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::referee::TeamSide;

    #[test]
    fn shards_split_the_matches_between_them() {
        let plan = |shard| TournamentPlan {
            setup: MatchSetup::with_players(vec![(TeamSide::Home, 1)], 0),
            matches: 7,
            first_seed: 10,
            shard,
        };
        assert_eq!(plan((1, 1)).indices(), (0..7).collect::<Vec<_>>());
        assert_eq!(plan((1, 3)).indices(), [0, 3, 6]);
        assert_eq!(plan((3, 3)).indices(), [2, 5]);
        let all: usize = (1..=3).map(|shard| plan((shard, 3)).indices().len()).sum();
        assert_eq!(all, 7);
    }
}
