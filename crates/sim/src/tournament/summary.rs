//! A tournament's summary from the home team's side: the mean goal difference with its 95%
//! confidence interval (Student's t over the matches), wins, draws, losses and goals.

use serde::{Deserialize, Serialize};

use super::MatchOutcome;

/// The summary of a set of match outcomes (the `--summary` document).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TournamentSummary {
    /// How many matches.
    pub matches: u64,
    /// The home team's play.
    pub home: String,
    /// The away team's play.
    pub away: String,
    /// Home goals less away goals, the mean over the matches.
    pub goal_difference_mean: f64,
    /// The 95% confidence interval of that mean (Student's t; the mean itself for one match).
    pub ci95: [f64; 2],
    /// Matches the home team won, ...
    pub wins: u64,
    /// ... drew ...
    pub draws: u64,
    /// ... and lost.
    pub losses: u64,
    /// Goals the home team scored over all the matches.
    pub goals_for: u64,
    /// Goals it let in.
    pub goals_against: u64,
}

impl TournamentSummary {
    /// The summary of `outcomes` (in any order: they are taken by their index), or `None` when
    /// there are none.
    pub fn of(outcomes: &[MatchOutcome]) -> Option<Self> {
        let mut ordered: Vec<&MatchOutcome> = outcomes.iter().collect();
        ordered.sort_by_key(|outcome| outcome.index);
        let first = ordered.first()?;
        let differences: Vec<f64> = ordered.iter().map(|outcome| outcome.goal_difference() as f64).collect();
        let n = differences.len() as f64;
        let mean = differences.iter().sum::<f64>() / n;
        let half_width = if differences.len() < 2 {
            0.0
        } else {
            let variance = differences.iter().map(|value| (value - mean).powi(2)).sum::<f64>() / (n - 1.0);
            student_t_975(differences.len() as u64 - 1) * (variance / n).sqrt()
        };
        let count = |keep: fn(i64) -> bool| ordered.iter().filter(|outcome| keep(outcome.goal_difference())).count();
        Some(Self {
            matches: ordered.len() as u64,
            home: first.home.play.clone(),
            away: first.away.play.clone(),
            goal_difference_mean: mean,
            ci95: [mean - half_width, mean + half_width],
            wins: count(|difference| difference > 0) as u64,
            draws: count(|difference| difference == 0) as u64,
            losses: count(|difference| difference < 0) as u64,
            goals_for: ordered.iter().map(|outcome| u64::from(outcome.home.goals)).sum(),
            goals_against: ordered.iter().map(|outcome| u64::from(outcome.away.goals)).sum(),
        })
    }
}

/// The 97.5% quantiles of Student's t for 1 to 30 degrees of freedom (the published table).
const T_975: [f64; 30] = [
    12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157, 2.228139, 2.200985,
    2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922, 2.093024, 2.085963, 2.079614, 2.073873,
    2.068658, 2.063899, 2.059539, 2.055529, 2.051831, 2.048407, 2.045230, 2.042272,
];

/// The 97.5% quantile of Student's t with `degrees` degrees of freedom (the half-width factor of a
/// 95% interval): the table up to 30, beyond it the Cornish-Fisher expansion about the normal's
/// 1.96 (within 0.0005 there).
pub fn student_t_975(degrees: u64) -> f64 {
    const Z: f64 = 1.959_963_984_540_054;
    if let Some(&quantile) = T_975.get(degrees.max(1) as usize - 1) {
        return quantile;
    }
    let degrees = degrees as f64;
    let (z3, z5, z7) = (Z.powi(3), Z.powi(5), Z.powi(7));
    Z + (z3 + Z) / (4.0 * degrees)
        + (5.0 * z5 + 16.0 * z3 + 3.0 * Z) / (96.0 * degrees.powi(2))
        + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * Z) / (384.0 * degrees.powi(3))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tournament::{RoleShares, TeamOutcome};

    fn outcome(index: u64, home: u32, away: u32) -> MatchOutcome {
        let team = |play: &str, goals| TeamOutcome {
            play: play.to_owned(),
            goals,
            penalties: Default::default(),
            roles: RoleShares::default(),
        };
        MatchOutcome {
            index,
            seed: index,
            perception: "modelled".to_owned(),
            half_minutes: 10.0,
            home: team("cmpack", home),
            away: team("chasers", away),
        }
    }

    #[test]
    fn the_t_quantiles_match_the_tables() {
        // Published 97.5% quantiles beyond the table: 31, 40, 60, 99, 120 degrees of freedom.
        for (degrees, table) in [(31, 2.039513), (40, 2.021075), (60, 2.000298), (99, 1.984217), (120, 1.979930)] {
            assert!((student_t_975(degrees) - table).abs() < 0.0005, "{degrees}: {}", student_t_975(degrees));
        }
        assert_eq!(student_t_975(3), 3.182446);
        assert!((2..=30).all(|degrees| student_t_975(degrees) < student_t_975(degrees - 1)), "falling");
    }

    #[test]
    fn the_summary_counts_from_the_home_side_in_any_order() {
        let outcomes = [outcome(2, 1, 1), outcome(0, 3, 0), outcome(1, 0, 1)];
        let summary = TournamentSummary::of(&outcomes).unwrap();
        assert_eq!((summary.matches, summary.wins, summary.draws, summary.losses), (3, 1, 1, 1));
        assert_eq!((summary.goals_for, summary.goals_against), (4, 2));
        assert!((summary.goal_difference_mean - 2.0 / 3.0).abs() < 1e-12);
        // Differences 3, -1, 0: sample variance 13/3, so the standard error is the root of 13/9; t(2) = 4.3027.
        let half = 4.302_653 * (13.0_f64 / 9.0).sqrt();
        assert!((summary.ci95[1] - summary.goal_difference_mean - half).abs() < 1e-9, "{summary:?}");
        let reversed: Vec<MatchOutcome> = outcomes.iter().rev().cloned().collect();
        assert_eq!(TournamentSummary::of(&reversed), Some(summary));
        assert_eq!(TournamentSummary::of(&[]), None);
    }
}
