//! How many packets a receiver refused, by reason.

use super::decode::PacketRejection;

/// The number of packets refused for each reason.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RejectionCounts {
    /// Shorter than a packet.
    pub truncated: u64,
    /// Longer than a packet.
    pub oversized: u64,
    /// Not starting with the magic.
    pub not_a_team_packet: u64,
    /// Of another layout version.
    pub wrong_version: u64,
    /// Damaged: the checksum did not match.
    pub checksum_mismatch: u64,
    /// Of another team.
    pub foreign_team: u64,
    /// With a field out of range.
    pub out_of_range: u64,
}

impl RejectionCounts {
    /// Counts one refused packet.
    pub fn count(&mut self, rejection: &PacketRejection) {
        let counter = match rejection {
            PacketRejection::Truncated { .. } => &mut self.truncated,
            PacketRejection::Oversized { .. } => &mut self.oversized,
            PacketRejection::NotATeamPacket => &mut self.not_a_team_packet,
            PacketRejection::WrongVersion { .. } => &mut self.wrong_version,
            PacketRejection::ChecksumMismatch => &mut self.checksum_mismatch,
            PacketRejection::ForeignTeam { .. } => &mut self.foreign_team,
            PacketRejection::OutOfRange(_) => &mut self.out_of_range,
        };
        *counter = counter.saturating_add(1);
    }

    /// All the refused packets.
    pub fn total(&self) -> u64 {
        self.truncated
            + self.oversized
            + self.not_a_team_packet
            + self.wrong_version
            + self.checksum_mismatch
            + self.foreign_team
            + self.out_of_range
    }
}
