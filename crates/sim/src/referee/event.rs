//! What the referee calls: each event with its time, and the team and player it concerns.

use serde::{Deserialize, Serialize};

/// The two teams: home attacks the +x goal of the field frame the simulator keeps (the home
/// team's own), away the -x goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TeamSide {
    /// Attacks +x.
    Home,
    /// Attacks -x.
    Away,
}

impl TeamSide {
    /// Both teams, home first.
    pub const BOTH: [TeamSide; 2] = [TeamSide::Home, TeamSide::Away];

    /// `home` or `away`, as files and messages name it.
    pub fn name(self) -> &'static str {
        match self {
            TeamSide::Home => "home",
            TeamSide::Away => "away",
        }
    }

    /// The other team.
    pub fn other(self) -> TeamSide {
        match self {
            TeamSide::Home => TeamSide::Away,
            TeamSide::Away => TeamSide::Home,
        }
    }

    /// +1 for home (it attacks +x), -1 for away.
    pub fn attack_sign(self) -> f64 {
        match self {
            TeamSide::Home => 1.0,
            TeamSide::Away => -1.0,
        }
    }

    /// 0 for home, 1 for away: the team's slot in per-team arrays.
    pub fn index(self) -> usize {
        match self {
            TeamSide::Home => 0,
            TeamSide::Away => 1,
        }
    }

    /// The team number its team packets carry: 1 for home, 2 for away.
    pub fn team_number(self) -> u8 {
        self.index() as u8 + 1
    }
}

/// Why a robot was penalised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PenaltyReason {
    /// It held the ball longer than allowed.
    BallHolding,
    /// A field player inside its own penalty area.
    IllegalDefender,
    /// Picked up by hand (a robot that broke down, or one a test takes off).
    PickedUp,
}

/// What happened.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum EventKind {
    /// A half began (1 or 2).
    HalfStarted {
        /// Which half.
        half: u8,
    },
    /// The team kicked off.
    KickOff,
    /// The team scored.
    Goal,
    /// The player was penalised.
    Penalty {
        /// Why.
        reason: PenaltyReason,
    },
    /// The player came back from a penalty.
    Returned,
    /// The ball had not moved for too long and was put back in play.
    BallPlacedBack,
    /// A half ended.
    HalfEnded {
        /// Which half.
        half: u8,
    },
    /// The match ended.
    Finished,
}

impl EventKind {
    /// The kind's name, as the record writes it: `goal`, `penalty`, `kick_off` ...
    pub fn name(&self) -> &'static str {
        match self {
            EventKind::HalfStarted { .. } => "half_started",
            EventKind::KickOff => "kick_off",
            EventKind::Goal => "goal",
            EventKind::Penalty { .. } => "penalty",
            EventKind::Returned => "returned",
            EventKind::BallPlacedBack => "ball_placed_back",
            EventKind::HalfEnded { .. } => "half_ended",
            EventKind::Finished => "finished",
        }
    }
}

/// One call of the referee.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RefereeEvent {
    /// Match time, seconds.
    pub t: f64,
    /// What.
    #[serde(flatten)]
    pub kind: EventKind,
    /// The team it concerns, if one.
    pub team: Option<TeamSide>,
    /// The player it concerns, if one.
    pub player: Option<u8>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_kind_is_named_as_the_record_writes_it() {
        let kinds = [
            EventKind::HalfStarted { half: 1 },
            EventKind::KickOff,
            EventKind::Goal,
            EventKind::Penalty { reason: PenaltyReason::IllegalDefender },
            EventKind::Returned,
            EventKind::BallPlacedBack,
            EventKind::HalfEnded { half: 2 },
            EventKind::Finished,
        ];
        for kind in kinds {
            let written = serde_json::to_value(kind).unwrap();
            assert_eq!(written["kind"], kind.name(), "{written}");
        }
    }
}
