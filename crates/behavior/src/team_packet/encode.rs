//! Writing a team packet's bytes.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field;
use cmpack_geometry::nalgebra::Matrix2;

use super::checksum::fletcher16;
use super::fixed_point::{Spread, long_steps, signed_steps, unsigned_steps};
use super::layout::{
    BALL_AGE_SECONDS_PER_STEP, BALL_FLAG, BALL_SIZE, CHECKED_SIZE, CORRELATION_PER_STEP, GOALIE_FLAG, MAGIC,
    METRES_PER_STEP, PACKET_SIZE, PENALISED_FLAG, RADIANS_PER_STEP, SEES_BALL_FLAG, SENT_AT_SECONDS_PER_STEP, VERSION,
    role_code,
};
use super::packet::TeamPacket;

/// The bytes of `packet` in the version-2 layout (see the module's table). Every packet can be
/// written: values beyond a field's range are sent as its nearest limit, and a player number
/// outside 1 to 4 as it is, which [`decode`](super::decode) then refuses.
pub fn encode(packet: &TeamPacket) -> [u8; PACKET_SIZE] {
    let mut writer = PacketWriter { bytes: [0; PACKET_SIZE], length: 0 };
    writer.put(&MAGIC);
    writer.put(&[VERSION, packet.team, packet.player, role_code(packet.role), flags(packet)]);
    writer.put(&packet.sequence.to_le_bytes());
    writer.put(&long_steps(packet.sent_at, SENT_AT_SECONDS_PER_STEP).to_le_bytes());
    writer.point(packet.robot_to_field.origin());
    writer.put(&signed_steps(packet.robot_to_field.theta(), RADIANS_PER_STEP).to_le_bytes());
    writer.spread(&packet.pose_uncertainty.position_covariance);
    writer.put(&unsigned_steps(packet.pose_uncertainty.heading_variance.sqrt(), RADIANS_PER_STEP).to_le_bytes());
    if let Some(ball) = &packet.ball {
        writer.point(ball.position.mean);
        writer.spread(&ball.position.covariance);
        writer.put(&unsigned_steps(ball.seen_ago, BALL_AGE_SECONDS_PER_STEP).to_le_bytes());
    } else {
        writer.put(&[0; BALL_SIZE]);
    }
    debug_assert_eq!(writer.length, CHECKED_SIZE, "the fields fill the bytes before the checksum");
    let checksum = fletcher16(&writer.bytes[..CHECKED_SIZE]);
    writer.put(&checksum.to_le_bytes());
    writer.bytes
}

/// The flag byte of `packet`.
fn flags(packet: &TeamPacket) -> u8 {
    let flag = |set: bool, bit: u8| if set { bit } else { 0 };
    flag(packet.goalie, GOALIE_FLAG)
        | flag(packet.sees_ball, SEES_BALL_FLAG)
        | flag(packet.ball.is_some(), BALL_FLAG)
        | flag(packet.penalised, PENALISED_FLAG)
}

/// Lays fields down one after the other.
struct PacketWriter {
    bytes: [u8; PACKET_SIZE],
    length: usize,
}

impl PacketWriter {
    /// Appends `field`.
    fn put(&mut self, field: &[u8]) {
        self.bytes[self.length..self.length + field.len()].copy_from_slice(field);
        self.length += field.len();
    }

    /// Appends a point's x and y, in millimetres.
    fn point(&mut self, point: Point2<Field>) {
        self.put(&signed_steps(point.x, METRES_PER_STEP).to_le_bytes());
        self.put(&signed_steps(point.y, METRES_PER_STEP).to_le_bytes());
    }

    /// Appends a covariance's two deviations, in millimetres, and its correlation.
    fn spread(&mut self, covariance: &Matrix2<f64>) {
        let spread = Spread::of(covariance);
        self.put(&unsigned_steps(spread.x_deviation, METRES_PER_STEP).to_le_bytes());
        self.put(&unsigned_steps(spread.y_deviation, METRES_PER_STEP).to_le_bytes());
        self.put(&signed_steps(spread.correlation, CORRELATION_PER_STEP).to_le_bytes());
    }
}
