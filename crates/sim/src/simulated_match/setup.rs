//! What a match is played with: the field, who plays, the seed, the half's length, and every
//! part's constants.

use cmpack_agent::{AgentParameters, ChaserParameters};
use cmpack_aibo::Ers210Body;
use cmpack_field::Field;
use cmpack_localization::{MotionModel, ObservationModel, PcblParameters};
use cmpack_vision::objects::ObjectParameters;
use cmpack_vision::sonar::SonarParameters;
use cmpack_world::{RadialParameters, WorldParameters};

use crate::physics::PhysicsParameters;
use crate::referee::{RefereeParameters, TeamSide};
use crate::{NetworkParameters, WalkSlip};

/// Everything a match is played with.
#[derive(Debug, Clone, PartialEq)]
pub struct MatchSetup {
    /// The field, in the home team's frame.
    pub field: Field,
    /// The robots: their team and player number (1 is the goalie).
    pub players: Vec<(TeamSide, u8)>,
    /// The seed of every random stream.
    pub seed: u64,
    /// The physics.
    pub physics: PhysicsParameters,
    /// The rules.
    pub referee: RefereeParameters,
    /// The team network.
    pub network: NetworkParameters,
    /// How the walks slip.
    pub slip: WalkSlip,
    /// The robots' body.
    pub body: Ers210Body,
    /// The agents' constants.
    pub agent: AgentParameters,
    /// The chasers' constants.
    pub chaser: ChaserParameters,
    /// The vision's detectors.
    pub objects: ObjectParameters,
    /// The visual sonar.
    pub sonar: SonarParameters,
    /// Localization.
    pub observation_model: ObservationModel,
    /// Localization's odometry noise.
    pub motion_model: MotionModel,
    /// PCBL.
    pub pcbl: PcblParameters,
    /// The world model.
    pub world: WorldParameters,
    /// The radial model.
    pub radial: RadialParameters,
}

impl MatchSetup {
    /// Four robots a side (player 1 each side's goalie), every constant at its default.
    pub fn four_a_side(seed: u64) -> Self {
        let players = TeamSide::BOTH.into_iter().flat_map(|side| (1..=4).map(move |player| (side, player))).collect();
        Self::with_players(players, seed)
    }

    /// These robots, every constant at its default.
    pub fn with_players(players: Vec<(TeamSide, u8)>, seed: u64) -> Self {
        Self {
            field: Field::default(),
            players,
            seed,
            physics: PhysicsParameters::default(),
            referee: RefereeParameters::default(),
            network: NetworkParameters::default(),
            slip: WalkSlip::default(),
            body: Ers210Body::default(),
            agent: AgentParameters::default(),
            chaser: ChaserParameters::default(),
            objects: ObjectParameters::default(),
            sonar: SonarParameters::default(),
            observation_model: ObservationModel::default(),
            motion_model: MotionModel::default(),
            pcbl: PcblParameters::default(),
            world: WorldParameters::default(),
            radial: RadialParameters::default(),
        }
    }
}
