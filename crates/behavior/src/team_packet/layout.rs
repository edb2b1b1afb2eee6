//! The constants of the byte layout: the format's marks and sizes, the fixed-point steps, the
//! flag bits and the roles' codes.

use crate::Role;

/// The first two bytes of every team packet.
pub const MAGIC: [u8; 2] = *b"CM";
/// The version of the layout this build writes and reads.
pub const VERSION: u8 = 2;
/// The bytes of a version-2 packet, checksum included.
pub const PACKET_SIZE: usize = 41;
/// The most a team packet may take: the RoboCup Standard Platform League's limit today.
pub const MAX_PACKET_SIZE: usize = 128;
/// The highest player number; players are numbered from 1.
pub const MAX_PLAYER: u8 = 4;

/// The step of positions and position deviations, metres (millimetres).
pub const METRES_PER_STEP: f64 = 0.001;
/// The step of the heading and its deviation, radians.
pub const RADIANS_PER_STEP: f64 = 1e-4;
/// The step of a correlation coefficient.
pub const CORRELATION_PER_STEP: f64 = 1e-4;
/// The step of the send time, seconds (milliseconds).
pub const SENT_AT_SECONDS_PER_STEP: f64 = 0.001;
/// The step of the time since the sender saw the ball, seconds.
pub const BALL_AGE_SECONDS_PER_STEP: f64 = 0.01;

/// The largest heading, in steps: pi rounded; headings are in [-HEADING_STEPS, HEADING_STEPS].
pub const HEADING_STEPS: i16 = 31_416;
/// A correlation of 1, in steps; correlations are in [-CORRELATION_STEPS, CORRELATION_STEPS].
pub const CORRELATION_STEPS: i16 = 10_000;

/// The bytes before the ones the checksum covers end: all but the checksum's two.
pub(super) const CHECKED_SIZE: usize = PACKET_SIZE - 2;
/// The bytes of the ball estimate (position, spread, age), 0 when there is none.
pub(super) const BALL_SIZE: usize = 12;
/// The bytes that say what a packet is (magic and version), read before its length is judged.
pub(super) const HEADER_SIZE: usize = MAGIC.len() + 1;

/// Flag bit: the sender is the goalie.
pub(super) const GOALIE_FLAG: u8 = 1 << 0;
/// Flag bit: the sender sees the ball itself.
pub(super) const SEES_BALL_FLAG: u8 = 1 << 1;
/// Flag bit: the packet carries a ball estimate.
pub(super) const BALL_FLAG: u8 = 1 << 2;
/// Flag bit: the sender is penalised (off the field), so it plays no role for now.
pub(super) const PENALISED_FLAG: u8 = 1 << 3;
/// Every flag bit version 2 knows; the others are 0.
pub(super) const KNOWN_FLAGS: u8 = GOALIE_FLAG | SEES_BALL_FLAG | BALL_FLAG | PENALISED_FLAG;

/// A role's code on the wire.
pub(super) fn role_code(role: Role) -> u8 {
    match role {
        Role::Goalie => 0,
        Role::PrimaryAttacker => 1,
        Role::DefensiveSupporter => 2,
        Role::OffensiveSupporter => 3,
    }
}

/// The role with this code, if any.
pub(super) fn role_of_code(code: u8) -> Option<Role> {
    match code {
        0 => Some(Role::Goalie),
        1 => Some(Role::PrimaryAttacker),
        2 => Some(Role::DefensiveSupporter),
        3 => Some(Role::OffensiveSupporter),
        _ => None,
    }
}

const _: () = assert!(PACKET_SIZE <= MAX_PACKET_SIZE);
