//! CMPack'02 team play (report, section 4), and the interface every team's play is written
//! against: a [`Behaviour`] takes the robot's [`Situation`] and gives a [`Decision`]. Here: the
//! team packet every robot broadcasts twice a second (4.1) and what a robot keeps of its
//! teammates' packets, the roles and how they are auctioned (4.2), the supporters' positioning by
//! potential fields (4.3), the primary attacker and the goalie (4.4), all played by
//! [`CmpackPlayer`](team_play::CmpackPlayer); and the baseline team the CMPack team is measured
//! against ([`Chaser`]).

mod behaviour;
mod chaser;
mod game_state;
mod heard_teammates;
pub mod potential_fields;
mod role;
pub mod team_packet;
pub mod team_play;
mod walking;

pub use behaviour::{Behaviour, Decision, Look, MotionIntent, PlayerIdentity, Situation};
pub use chaser::{Chaser, ChaserParameters};
pub use game_state::GameState;
pub use heard_teammates::{HeardPacket, HeardTeammates};
pub use role::Role;
pub use team_packet::{
    BallReport, PacketField, PacketRejection, PoseUncertainty, RejectionCounts, TeamPacket, decode, encode,
};
