//! A team message as a team packet carries it, and back: the packet adds what the message does
//! not hold (team, sequence number, role, the pose's uncertainty, the ball's age), so those are
//! given when a message is packed and dropped when one is unpacked.

use cmpack_behavior::{BallReport, PoseUncertainty, Role, TeamPacket};

use crate::TeamMessage;

/// What a team packet holds beyond a [`TeamMessage`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PacketContext {
    /// The sender's team number.
    pub team: u8,
    /// The sender's count of its packets.
    pub sequence: u16,
    /// The role the sender is playing.
    pub role: Role,
    /// How sure the sender is of its pose.
    pub pose_uncertainty: PoseUncertainty,
    /// Seconds since the sender last saw the ball itself (sent only with a ball estimate).
    pub ball_seen_ago: f64,
}

impl TeamMessage {
    /// The packet of this message, with what `context` adds.
    pub fn to_packet(&self, context: &PacketContext) -> TeamPacket {
        TeamPacket {
            team: context.team,
            player: self.player,
            sequence: context.sequence,
            sent_at: self.sent_at,
            robot_to_field: self.robot_to_field,
            pose_uncertainty: context.pose_uncertainty,
            ball: self.ball.map(|position| BallReport { position, seen_ago: context.ball_seen_ago }),
            sees_ball: self.sees_ball,
            goalie: self.goalie,
            role: context.role,
        }
    }

    /// The message a packet carries, without what only the packet holds.
    pub fn from_packet(packet: &TeamPacket) -> Self {
        TeamMessage {
            player: packet.player,
            sent_at: packet.sent_at,
            robot_to_field: packet.robot_to_field,
            ball: packet.ball.map(|ball| ball.position),
            sees_ball: packet.sees_ball,
            goalie: packet.goalie,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_behavior::{decode, encode};
    use cmpack_geometry::nalgebra::Matrix2;
    use cmpack_geometry::{Gaussian2, Isometry2, Point2};

    fn message() -> TeamMessage {
        TeamMessage {
            player: 2,
            sent_at: 12.5,
            robot_to_field: Isometry2::new(0.5, -0.25, 0.75),
            ball: Some(Gaussian2::isotropic(Point2::new(1.0, 0.5), 0.125)),
            sees_ball: true,
            goalie: false,
        }
    }

    fn context() -> PacketContext {
        PacketContext {
            team: 9,
            sequence: 25,
            role: Role::PrimaryAttacker,
            pose_uncertainty: PoseUncertainty {
                position_covariance: Matrix2::identity() * 0.0625,
                heading_variance: 0.01,
            },
            ball_seen_ago: 0.5,
        }
    }

    #[test]
    fn a_message_packed_and_unpacked_is_the_same_message() {
        let packet = message().to_packet(&context());
        assert_eq!((packet.team, packet.sequence, packet.role), (9, 25, Role::PrimaryAttacker));
        assert_eq!(packet.ball.map(|ball| ball.seen_ago), Some(0.5));
        assert_eq!(TeamMessage::from_packet(&packet), message());
    }

    #[test]
    fn a_message_survives_the_bytes_when_its_numbers_are_whole_steps() {
        let packet = decode(&encode(&message().to_packet(&context())), 9).unwrap();
        assert_eq!(TeamMessage::from_packet(&packet), message());
        let without_ball = TeamMessage { ball: None, sees_ball: false, ..message() };
        let packet = decode(&encode(&without_ball.to_packet(&context())), 9).unwrap();
        assert_eq!(TeamMessage::from_packet(&packet), without_ball);
    }
}
