//! CMPack'02 team play (report, section 4). So far: the team packet every robot broadcasts twice a
//! second (4.1), the roles the team's robots take, and the supporters' positioning by potential
//! fields (4.3).

pub mod potential_fields;
mod role;
pub mod team_packet;

pub use role::Role;
pub use team_packet::{
    BallReport, PacketField, PacketRejection, PoseUncertainty, RejectionCounts, TeamPacket, decode, encode,
};
