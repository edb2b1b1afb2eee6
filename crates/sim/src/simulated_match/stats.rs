//! Each robot's match in numbers: how far it walked, how often it kicked and touched the ball, its
//! penalties, how well it knew where it was, and how often it saw the ball.

use serde::{Deserialize, Serialize};

use crate::localization_eval::{mean, percentile};
use crate::referee::{EventKind, TeamSide};
use crate::simulated_match::MatchRecord;

/// One robot's numbers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlayerStats {
    /// Its team.
    pub team: TeamSide,
    /// Its player number.
    pub player: u8,
    /// Metres walked on the field.
    pub distance_walked_m: f64,
    /// Kicks that met the ball.
    pub ball_touches: u32,
    /// Kicks played (met the ball or not).
    pub kicks: u32,
    /// Goals: the team's goals where this robot touched the ball last.
    pub goals: u32,
    /// Times penalised.
    pub penalties: u32,
    /// Mean distance of its belief from the truth on the field, metres.
    pub localization_error_mean_m: Option<f64>,
    /// 90th percentile of that distance, metres.
    pub localization_error_p90_m: Option<f64>,
    /// The fraction of its frames on the field in which it saw the ball.
    pub saw_ball_fraction: Option<f64>,
}

/// Counts a robot keeps during play.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlayCounts {
    /// Metres walked on the field.
    pub distance_walked: f64,
    /// Kicks that met the ball.
    pub touches: u32,
    /// Kicks played.
    pub kicks: u32,
    /// Goals credited.
    pub goals: u32,
}

/// The numbers of robot `index` from the record and its counts.
pub fn player_stats(record: &MatchRecord, index: usize, counts: &PlayCounts) -> Option<PlayerStats> {
    let first = record.frames.first()?.robots.get(index)?;
    let (team, player) = (first.truth.team, first.truth.player);
    let on_field: Vec<_> = record
        .frames
        .iter()
        .filter_map(|frame| frame.robots.get(index))
        .filter(|robot| !robot.truth.penalised)
        .collect();
    let errors: Vec<f64> = on_field
        .iter()
        .filter_map(|robot| {
            robot.belief.map(|belief| (belief.pose[0] - robot.truth.x).hypot(belief.pose[1] - robot.truth.y))
        })
        .collect();
    let saw = on_field.iter().filter(|robot| robot.sees_ball).count();
    let penalties = record
        .events
        .iter()
        .filter(|event| {
            matches!(event.kind, EventKind::Penalty { .. }) && event.team == Some(team) && event.player == Some(player)
        })
        .count() as u32;
    let some = |value: f64| (!value.is_nan()).then_some(value);
    Some(PlayerStats {
        team,
        player,
        distance_walked_m: counts.distance_walked,
        ball_touches: counts.touches,
        kicks: counts.kicks,
        goals: counts.goals,
        penalties,
        localization_error_mean_m: some(mean(&errors)),
        localization_error_p90_m: some(percentile(&errors, 0.9)),
        saw_ball_fraction: (!on_field.is_empty()).then(|| saw as f64 / on_field.len() as f64),
    })
}
