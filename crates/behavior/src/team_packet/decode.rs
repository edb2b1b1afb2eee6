//! Reading a team packet's bytes, and why a packet is refused.

use std::fmt;

use cmpack_geometry::frames::Field;
use cmpack_geometry::nalgebra::Matrix2;
use cmpack_geometry::{Gaussian2, Isometry2, Point2};

use super::checksum::fletcher16;
use super::fixed_point::Spread;
use super::layout::{
    BALL_AGE_SECONDS_PER_STEP, BALL_FLAG, CHECKED_SIZE, CORRELATION_PER_STEP, CORRELATION_STEPS, GOALIE_FLAG,
    HEADER_SIZE, HEADING_STEPS, KNOWN_FLAGS, MAGIC, MAX_PLAYER, METRES_PER_STEP, PACKET_SIZE, PENALISED_FLAG,
    RADIANS_PER_STEP, SEES_BALL_FLAG, SENT_AT_SECONDS_PER_STEP, VERSION, role_of_code,
};
use super::packet::{BallReport, PoseUncertainty, TeamPacket};

/// Why [`decode`] refused some bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum PacketRejection {
    /// Fewer bytes than a packet of this version has.
    #[error("a team packet of {length} bytes is truncated (version {VERSION} has {PACKET_SIZE})")]
    Truncated {
        /// How many bytes there were.
        length: usize,
    },
    /// More bytes than a packet of this version has.
    #[error("a team packet of {length} bytes is oversized (version {VERSION} has {PACKET_SIZE})")]
    Oversized {
        /// How many bytes there were.
        length: usize,
    },
    /// The bytes do not start with the team packet's magic.
    #[error("not a team packet: the first bytes are not \"CM\"")]
    NotATeamPacket,
    /// A packet of another layout version.
    #[error("a team packet of version {version}; this build reads version {VERSION}")]
    WrongVersion {
        /// The packet's version.
        version: u8,
    },
    /// The checksum does not match the bytes: the packet was damaged.
    #[error("a team packet whose checksum does not match its bytes")]
    ChecksumMismatch,
    /// A packet of another team.
    #[error("a team packet of team {team}, not of team {expected}")]
    ForeignTeam {
        /// The packet's team number.
        team: u8,
        /// The receiver's team number.
        expected: u8,
    },
    /// A field holds a value its layout does not allow.
    #[error("a team packet whose {0} is out of range")]
    OutOfRange(PacketField),
}

/// The fields whose values [`decode`] checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PacketField {
    /// The player number, 1 to 4.
    Player,
    /// The role's code, 0 to 3.
    Role,
    /// The flag byte: only the bits the version knows.
    Flags,
    /// The heading, within pi.
    Heading,
    /// The correlation of the position's x and y, within 1.
    PositionCorrelation,
    /// The correlation of the ball's x and y, within 1.
    BallCorrelation,
}

impl fmt::Display for PacketField {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(match self {
            PacketField::Player => "player number",
            PacketField::Role => "role",
            PacketField::Flags => "flags",
            PacketField::Heading => "heading",
            PacketField::PositionCorrelation => "position correlation",
            PacketField::BallCorrelation => "ball correlation",
        })
    }
}

/// The packet in `bytes`, if they are a whole, undamaged version-2 packet of team `expected_team`
/// whose every field is in range; else why not. Any bytes at all can be given.
pub fn decode(bytes: &[u8], expected_team: u8) -> Result<TeamPacket, PacketRejection> {
    let length = bytes.len();
    let header = bytes.get(..HEADER_SIZE).ok_or(PacketRejection::Truncated { length })?;
    if header[..MAGIC.len()] != MAGIC {
        return Err(PacketRejection::NotATeamPacket);
    }
    if header[MAGIC.len()] != VERSION {
        return Err(PacketRejection::WrongVersion { version: header[MAGIC.len()] });
    }
    let bytes: &[u8; PACKET_SIZE] = bytes.try_into().map_err(|_| {
        if length < PACKET_SIZE { PacketRejection::Truncated { length } } else { PacketRejection::Oversized { length } }
    })?;
    let (checked, checksum) = bytes.split_at(CHECKED_SIZE);
    if checksum != fletcher16(checked).to_le_bytes() {
        return Err(PacketRejection::ChecksumMismatch);
    }
    read_fields(&mut PacketReader { bytes, position: HEADER_SIZE }, expected_team)
}

/// The fields after the header, checked.
fn read_fields(reader: &mut PacketReader, expected_team: u8) -> Result<TeamPacket, PacketRejection> {
    let team = reader.u8();
    if team != expected_team {
        return Err(PacketRejection::ForeignTeam { team, expected: expected_team });
    }
    let player = reader.u8();
    if !(1..=MAX_PLAYER).contains(&player) {
        return Err(PacketRejection::OutOfRange(PacketField::Player));
    }
    let role = role_of_code(reader.u8()).ok_or(PacketRejection::OutOfRange(PacketField::Role))?;
    let flags = reader.u8();
    if flags & !KNOWN_FLAGS != 0 {
        return Err(PacketRejection::OutOfRange(PacketField::Flags));
    }
    let sequence = reader.u16();
    let sent_at = f64::from(reader.u32()) * SENT_AT_SECONDS_PER_STEP;
    let origin = reader.point();
    let heading = reader.i16();
    if !(-HEADING_STEPS..=HEADING_STEPS).contains(&heading) {
        return Err(PacketRejection::OutOfRange(PacketField::Heading));
    }
    let robot_to_field = Isometry2::from_origin_and_heading(origin, f64::from(heading) * RADIANS_PER_STEP);
    let position_covariance = reader.covariance(PacketField::PositionCorrelation)?;
    let heading_variance = (f64::from(reader.u16()) * RADIANS_PER_STEP).powi(2);
    let ball_mean = reader.point();
    let ball_covariance = reader.covariance(PacketField::BallCorrelation)?;
    let seen_ago = f64::from(reader.u16()) * BALL_AGE_SECONDS_PER_STEP;
    Ok(TeamPacket {
        team,
        player,
        sequence,
        sent_at,
        robot_to_field,
        pose_uncertainty: PoseUncertainty { position_covariance, heading_variance },
        ball: (flags & BALL_FLAG != 0)
            .then(|| BallReport { position: Gaussian2::new(ball_mean, ball_covariance), seen_ago }),
        sees_ball: flags & SEES_BALL_FLAG != 0,
        penalised: flags & PENALISED_FLAG != 0,
        goalie: flags & GOALIE_FLAG != 0,
        role,
    })
}

/// Takes fields one after the other from a packet of the right length.
struct PacketReader<'a> {
    bytes: &'a [u8; PACKET_SIZE],
    position: usize,
}

impl PacketReader<'_> {
    /// The next `N` bytes.
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut field = [0; N];
        field.copy_from_slice(&self.bytes[self.position..self.position + N]);
        self.position += N;
        field
    }

    fn u8(&mut self) -> u8 {
        u8::from_le_bytes(self.take())
    }

    fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.take())
    }

    fn i16(&mut self) -> i16 {
        i16::from_le_bytes(self.take())
    }

    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }

    /// A point's x and y, from millimetres.
    fn point(&mut self) -> Point2<Field> {
        let x = f64::from(self.i16()) * METRES_PER_STEP;
        Point2::new(x, f64::from(self.i16()) * METRES_PER_STEP)
    }

    /// A covariance from its two deviations, in millimetres, and its correlation (`field`, which must be within 1).
    fn covariance(&mut self, field: PacketField) -> Result<Matrix2<f64>, PacketRejection> {
        let x_deviation = f64::from(self.u16()) * METRES_PER_STEP;
        let y_deviation = f64::from(self.u16()) * METRES_PER_STEP;
        let correlation = self.i16();
        if !(-CORRELATION_STEPS..=CORRELATION_STEPS).contains(&correlation) {
            return Err(PacketRejection::OutOfRange(field));
        }
        let correlation = f64::from(correlation) * CORRELATION_PER_STEP;
        Ok(Spread { x_deviation, y_deviation, correlation }.covariance())
    }
}
