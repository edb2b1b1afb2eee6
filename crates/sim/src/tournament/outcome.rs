//! One match's outcome, as a tournament keeps it (one JSON line each).

use std::collections::BTreeMap;

use cmpack_behavior::Role;
use serde::{Deserialize, Serialize};

use crate::referee::{EventKind, PenaltyReason, TeamSide};
use crate::simulated_match::SimulatedMatch;

/// How a team's robots on the field shared the playing time among their roles.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RoleShares {
    /// For each role (the behaviour's word for it), its share of the robot-frames of play.
    pub shares: BTreeMap<String, f64>,
    /// The share of the frames of play in which two or more robots of the team played the
    /// primary attacker at once.
    pub two_attackers: f64,
}

/// One team's side of a match.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TeamOutcome {
    /// Its play.
    pub play: String,
    /// Goals scored.
    pub goals: u32,
    /// Penalties, by reason.
    pub penalties: BTreeMap<String, u32>,
    /// Its roles over the match.
    pub roles: RoleShares,
}

/// One match of a tournament.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MatchOutcome {
    /// The match's place in the tournament, from 0.
    pub index: u64,
    /// Its seed.
    pub seed: u64,
    /// `rendered` or `modelled`.
    pub perception: String,
    /// The length of a half, minutes.
    pub half_minutes: f64,
    /// The home team (red).
    pub home: TeamOutcome,
    /// The away team (blue).
    pub away: TeamOutcome,
}

impl MatchOutcome {
    /// The outcome of the finished match `game`, the `index`th of its tournament.
    pub fn of(index: u64, seed: u64, half_minutes: f64, game: &SimulatedMatch) -> Self {
        let [home, away] = TeamSide::BOTH.map(|side| TeamOutcome {
            play: game.setup().teams[side.index()].name().to_owned(),
            goals: game.score()[side.index()],
            penalties: penalties(game, side),
            roles: role_shares(game, side),
        });
        Self { index, seed, perception: game.setup().perception.name().to_owned(), half_minutes, home, away }
    }

    /// The side of `side`.
    pub fn team(&self, side: TeamSide) -> &TeamOutcome {
        match side {
            TeamSide::Home => &self.home,
            TeamSide::Away => &self.away,
        }
    }

    /// True when `other` is a match of the same tournament: the same plays, perception and half.
    pub fn same_tournament(&self, other: &MatchOutcome) -> bool {
        (&self.home.play, &self.away.play, &self.perception, self.half_minutes)
            == (&other.home.play, &other.away.play, &other.perception, other.half_minutes)
    }

    /// Home goals less away goals.
    pub fn goal_difference(&self) -> i64 {
        i64::from(self.home.goals) - i64::from(self.away.goals)
    }
}

/// The penalties `side` was given, by reason.
fn penalties(game: &SimulatedMatch, side: TeamSide) -> BTreeMap<String, u32> {
    let mut counts = BTreeMap::new();
    for event in game.record().events.iter().filter(|event| event.team == Some(side)) {
        if let EventKind::Penalty { reason } = event.kind {
            let name = match reason {
                PenaltyReason::BallHolding => "ball_holding",
                PenaltyReason::IllegalDefender => "illegal_defender",
                PenaltyReason::PickedUp => "picked_up",
            };
            *counts.entry(name.to_owned()).or_insert(0) += 1;
        }
    }
    counts
}

/// How `side`'s robots on the field shared the recorded frames of play among their roles.
fn role_shares(game: &SimulatedMatch, side: TeamSide) -> RoleShares {
    let mut counts: BTreeMap<String, u64> = BTreeMap::new();
    let (mut frames, mut two_attackers, mut robot_frames) = (0_u64, 0_u64, 0_u64);
    for frame in &game.record().frames {
        let on_field: Vec<&str> = frame
            .robots
            .iter()
            .filter(|robot| robot.truth.team == side && !robot.truth.penalised)
            .map(|robot| robot.role.as_str())
            .filter(|role| !matches!(*role, "waiting" | "penalised"))
            .collect();
        if on_field.is_empty() {
            continue;
        }
        frames += 1;
        robot_frames += on_field.len() as u64;
        if on_field.iter().filter(|role| **role == Role::PrimaryAttacker.name()).count() >= 2 {
            two_attackers += 1;
        }
        for role in on_field {
            *counts.entry(role.to_owned()).or_insert(0) += 1;
        }
    }
    let share = |count: u64, of: u64| if of == 0 { 0.0 } else { count as f64 / of as f64 };
    RoleShares {
        shares: counts.into_iter().map(|(role, count)| (role, share(count, robot_frames))).collect(),
        two_attackers: share(two_attackers, frames),
    }
}
