//! The team packet: what each robot broadcasts to its teammates twice a second (report, section
//! 4.1), in a compact, versioned binary layout within the 128 bytes a packet may take.
//!
//! A packet holds all that a teammate needs to compute the sender's bids as the sender does (its
//! pose, its ball estimate, the goalie and sees-ball flags) and the sender's current role, so a
//! teammate can hold to the roles already taken. Everything is in the field frame of the sender's
//! team, which its teammates share.
//!
//! # Layout, version 2
//!
//! 41 bytes; numbers are little-endian; a quantity "in steps" is the nearest whole number of the
//! step [`layout`] names, and beyond its type's range it saturates.
//!
//! | offset | bytes | type | field | values |
//! | ---: | ---: | --- | --- | --- |
//! | 0 | 2 | bytes | magic | `C`, `M` |
//! | 2 | 1 | u8 | version | 1 |
//! | 3 | 1 | u8 | team number | the receiver's own, or the packet is foreign |
//! | 4 | 1 | u8 | player number | 1 to 4 |
//! | 5 | 1 | u8 | role | 0 goalie, 1 primary attacker, 2 defensive supporter, 3 offensive supporter |
//! | 6 | 1 | u8 | flags | bit 0 goalie, bit 1 sees the ball, bit 2 has a ball estimate, bit 3 penalised (off the field); the others 0 |
//! | 7 | 2 | u16 | sequence number | counts the sender's packets, wrapping |
//! | 9 | 4 | u32 | sent at | match time, ms |
//! | 13 | 2 | i16 | x | mm |
//! | 15 | 2 | i16 | y | mm |
//! | 17 | 2 | i16 | heading | 1e-4 rad, -31416 to 31416 (read as normalised to (-pi, pi]) |
//! | 19 | 2 | u16 | deviation of x | mm |
//! | 21 | 2 | u16 | deviation of y | mm |
//! | 23 | 2 | i16 | correlation of x and y | 1e-4, -10000 to 10000 |
//! | 25 | 2 | u16 | deviation of the heading | 1e-4 rad |
//! | 27 | 2 | i16 | ball x | mm; bytes 27 to 38 are 0 without a ball estimate |
//! | 29 | 2 | i16 | ball y | mm |
//! | 31 | 2 | u16 | deviation of ball x | mm |
//! | 33 | 2 | u16 | deviation of ball y | mm |
//! | 35 | 2 | i16 | correlation of ball x and y | 1e-4, -10000 to 10000 |
//! | 37 | 2 | u16 | since the sender saw the ball itself | 10 ms |
//! | 39 | 2 | u16 | Fletcher-16 checksum of bytes 0 to 38 | |
//!
//! A covariance travels as two deviations and a correlation, so whatever the bytes hold decodes to
//! a positive semi-definite matrix. Values beyond a field's range are sent as the nearest limit
//! (positions within 32.767 m, deviations up to 65.535 m and 6.5535 rad, send times up to 49 days,
//! ball ages up to 655.35 s); a NaN deviation or age is sent as the largest value (nothing is
//! known), any other NaN as 0.
//!
//! [`decode`] checks, in this order, that the bytes start as a packet (magic, else
//! [`PacketRejection::NotATeamPacket`]; fewer than 3 bytes are truncated), that the version is
//! this one, that the length is exactly [`layout::PACKET_SIZE`], the checksum, the team, and then
//! every field with codes or limits.

mod checksum;
mod decode;
mod encode;
mod fixed_point;
pub mod layout;
mod packet;
mod rejection_counts;

pub use decode::{PacketField, PacketRejection, decode};
pub use encode::encode;
pub use packet::{BallReport, PoseUncertainty, TeamPacket};
pub use rejection_counts::RejectionCounts;

#[cfg(test)]
mod tests;
