//! What a match is played with: the field, who plays, the seed, how the robots perceive, and every
//! part's constants (the half's length among the referee's).

use cmpack_agent::AgentParameters;
use cmpack_aibo::Ers210Body;
use cmpack_behavior::ChaserParameters;
use cmpack_behavior::potential_fields::PotentialParameters;
use cmpack_behavior::team_play::TeamPlayParameters;
use cmpack_field::Field;
use cmpack_localization::{MotionModel, ObservationModel, PcblParameters};
use cmpack_vision::objects::ObjectParameters;
use cmpack_vision::sonar::SonarParameters;
use cmpack_world::{RadialParameters, WorldParameters};

use crate::perception::PerceptionNoise;
use crate::physics::PhysicsParameters;
use crate::referee::{RefereeParameters, TeamSide};
use crate::simulated_match::{PlayerId, TeamPlay};
use crate::{NetworkParameters, WalkSlip};

/// How the robots perceive (DESIGN §3a); their software cannot tell which.
#[derive(Debug, Clone, Copy, PartialEq)]
#[expect(clippy::large_enum_variant, reason = "one per match; inline, the noise keeps it Copy like its parts")]
pub enum Perception {
    /// Each camera frame rendered from the robot's true pose, posture and head, and run through the
    /// whole vision and the visual sonar.
    Rendered,
    /// The vision's reports drawn from the truth (the same pose, posture and head) with this noise,
    /// without rendering; the visual sonar sees nothing.
    Modelled {
        /// The landmarks' noise.
        landmarks: ObservationModel,
        /// The ball's and the robots' noise.
        objects: PerceptionNoise,
    },
}

impl Perception {
    /// Modelled perception with the shipped fits.
    pub fn modelled() -> Self {
        Perception::Modelled { landmarks: ObservationModel::default(), objects: PerceptionNoise::default() }
    }

    /// `rendered` or `modelled`.
    pub fn name(&self) -> &'static str {
        match self {
            Perception::Rendered => "rendered",
            Perception::Modelled { .. } => "modelled",
        }
    }
}

/// Everything a match is played with.
#[derive(Debug, Clone, PartialEq)]
pub struct MatchSetup {
    /// The field, in the home team's frame.
    pub field: Field,
    /// The robots: their team and player number (1 is the goalie).
    pub players: Vec<(TeamSide, u8)>,
    /// Each side's play, home first.
    pub teams: [TeamPlay; 2],
    /// The seed of every random stream.
    pub seed: u64,
    /// How the robots perceive.
    pub perception: Perception,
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
    /// The CMPack team's constants.
    pub team_play: TeamPlayParameters,
    /// The CMPack supporters' potential fields.
    pub potential: PotentialParameters,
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
    /// The robot whose camera frames the record keeps (rendered perception only), if any.
    pub record_camera: Option<PlayerId>,
}

impl MatchSetup {
    /// Four robots a side (player 1 each side's goalie), chasers against chasers, every constant at
    /// its default, perceiving through rendered frames.
    pub fn four_a_side(seed: u64) -> Self {
        let players = TeamSide::BOTH.into_iter().flat_map(|side| (1..=4).map(move |player| (side, player))).collect();
        Self::with_players(players, seed)
    }

    /// These robots, chasers against chasers, every constant at its default, perceiving through
    /// rendered frames.
    pub fn with_players(players: Vec<(TeamSide, u8)>, seed: u64) -> Self {
        Self {
            field: Field::default(),
            players,
            teams: [TeamPlay::Chasers; 2],
            seed,
            perception: Perception::Rendered,
            physics: PhysicsParameters::default(),
            referee: RefereeParameters::default(),
            network: NetworkParameters::default(),
            slip: WalkSlip::default(),
            body: Ers210Body::default(),
            agent: AgentParameters::default(),
            chaser: ChaserParameters::default(),
            team_play: TeamPlayParameters::default(),
            potential: PotentialParameters::default(),
            objects: ObjectParameters::default(),
            sonar: SonarParameters::default(),
            observation_model: ObservationModel::default(),
            motion_model: MotionModel::default(),
            pcbl: PcblParameters::default(),
            world: WorldParameters::default(),
            radial: RadialParameters::default(),
            record_camera: None,
        }
    }
}
