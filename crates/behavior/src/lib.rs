//! CMPack'02 team play (report, section 4): the team packet every robot broadcasts twice a second,
//! and the roles the team's robots take.

mod role;
pub mod team_packet;

pub use role::Role;
pub use team_packet::{
    BallReport, PacketField, PacketRejection, PoseUncertainty, RejectionCounts, TeamPacket, decode, encode,
};
