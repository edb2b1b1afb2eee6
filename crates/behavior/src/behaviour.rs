//! The decision layer's interface: what a behaviour sees of the robot's situation, and what it
//! decides (a motion and where to look). The agent turns decisions into motion requests and head
//! angles; every team's play (the baseline chasers, the CMPack team) is a [`Behaviour`].

use cmpack_field::Field;
use cmpack_localization::PoseEstimate;
use cmpack_motion::{BodyVelocity, BuiltinScript, MotionStateKind};
use cmpack_world::WorldModel;

use crate::team_play::SupportPlan;
use crate::{GameState, HeardTeammates, Role, TeamPacket};

/// Who a robot is in its team.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct PlayerIdentity {
    /// The team's number (its team packets carry it).
    pub team: u8,
    /// Player number, 1 to 4; the goalie is player 1.
    pub player: u8,
    /// True for the goalie.
    pub goalie: bool,
}

impl PlayerIdentity {
    /// Player `player` (1 to 4) of team `team`, whose goalie is player 1.
    pub fn numbered(team: u8, player: u8) -> Self {
        Self { team, player, goalie: player == 1 }
    }
}

/// What a behaviour decides about: the robot's situation this frame.
#[derive(Debug, Clone, Copy)]
pub struct Situation<'a> {
    /// Match time, seconds.
    pub time: f64,
    /// Who the robot is.
    pub identity: PlayerIdentity,
    /// The referee's state.
    pub game_state: GameState,
    /// True while the robot is penalised.
    pub penalised: bool,
    /// Where the robot believes it is.
    pub robot: &'a PoseEstimate,
    /// What it believes of the field around it.
    pub world: &'a WorldModel,
    /// What its teammates told it.
    pub teammates: &'a HeardTeammates,
    /// What it last told them, if it has sent a packet yet.
    pub own_packet: Option<&'a TeamPacket>,
    /// The field.
    pub field: &'a Field,
    /// What the motion system is doing.
    pub motion_state: MotionStateKind,
}

/// A motion a behaviour asks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MotionIntent {
    /// Stand still.
    Stand,
    /// Walk at this velocity (the walk engine limits it).
    Walk(BodyVelocity),
    /// Play a motion script once (a kick, the trap).
    Play(BuiltinScript),
}

/// Where a behaviour wants the head to look.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Look {
    /// At the ball while it was seen lately, else scanning.
    Ball,
    /// Scanning for landmarks and the ball.
    Scan,
    /// Looking low round the robot for a ball it has lost.
    SearchBall,
    /// The head pressed down as far as it goes, straight ahead: holding a trapped ball under the chin.
    Hold,
}

/// What a behaviour decides.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decision {
    /// The motion.
    pub motion: MotionIntent,
    /// Where to look.
    pub look: Look,
}

/// A team's play for one robot.
pub trait Behaviour: Send {
    /// What to do this frame.
    fn decide(&mut self, situation: &Situation) -> Decision;

    /// What the robot is doing after its last decision, in a word or two (its role or its
    /// state: "goalie", "chasing"), for the record and the viewer.
    fn role(&self) -> &'static str;

    /// The team role the robot plays after its last decision, as its team packets report it.
    fn team_role(&self) -> Role;

    /// The supporter's plan its last decision followed, if it was a supporter's (for the record
    /// and the viewer); a team without potential fields has none.
    fn support_plan(&self) -> Option<&SupportPlan> {
        None
    }
}
