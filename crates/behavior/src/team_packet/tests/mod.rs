//! Tests of the codec as a whole: the layout and size, round trips, every rejection, and bytes of
//! any kind. Here are the packets they share.

mod byte_layout;
mod rejections;
mod robustness;
mod round_trip;

use cmpack_geometry::frames::Field;
use cmpack_geometry::nalgebra::Matrix2;
use cmpack_geometry::{Gaussian2, Isometry2, Point2};
use proptest::prelude::*;

use super::checksum::fletcher16;
use super::layout::{CHECKED_SIZE, MAX_PLAYER, PACKET_SIZE};
use super::{BallReport, PoseUncertainty, TeamPacket, encode};
use crate::Role;

/// A packet of player 3 of team 7, the offensive supporter, which sees the ball.
fn sample_packet() -> TeamPacket {
    TeamPacket {
        team: 7,
        player: 3,
        sequence: 0x1234,
        sent_at: 65.536,
        robot_to_field: Isometry2::new(-1.5, 0.75, 1.0),
        pose_uncertainty: PoseUncertainty {
            position_covariance: Gaussian2::<Field>::with_axes(Point2::origin(), 0.0, 0.2, 0.1).covariance,
            heading_variance: 0.05f64.powi(2),
        },
        ball: Some(BallReport {
            position: Gaussian2::with_axes(Point2::new(0.4, -0.3), 0.3, 0.08, 0.03),
            seen_ago: 0.25,
        }),
        sees_ball: true,
        goalie: false,
        penalised: false,
        role: Role::OffensiveSupporter,
    }
}

/// The sample's bytes.
fn sample_bytes() -> [u8; PACKET_SIZE] {
    encode(&sample_packet())
}

/// Makes the checksum match the other bytes again.
fn seal(bytes: &mut [u8; PACKET_SIZE]) {
    let checksum = fletcher16(&bytes[..CHECKED_SIZE]);
    bytes[CHECKED_SIZE..].copy_from_slice(&checksum.to_le_bytes());
}

/// True when `covariance` is positive semi-definite (to the rounding of its entries).
fn positive_semi_definite(covariance: &Matrix2<f64>) -> bool {
    let scale = covariance[(0, 0)] * covariance[(1, 1)];
    covariance[(0, 0)] >= 0.0 && covariance[(1, 1)] >= 0.0 && covariance.determinant() >= -1e-12 * scale
}

/// A Gaussian whose deviations the layout holds (up to 40 m, here), with any axes.
fn gaussian() -> impl Strategy<Value = Gaussian2<Field>> {
    (-32.767f64..=32.767, -32.767f64..=32.767, -4.0f64..4.0, 0.0f64..40.0, 0.0f64..40.0)
        .prop_map(|(x, y, angle, along, across)| Gaussian2::with_axes(Point2::new(x, y), angle, along, across))
}

/// Any packet whose values are within the layout's ranges.
fn valid_packet() -> impl Strategy<Value = TeamPacket> {
    let identity =
        (any::<u8>(), 1..=MAX_PLAYER, any::<u16>(), 0.0f64..=4.0e6, prop::sample::select(Role::ALL.to_vec()));
    let pose = (gaussian(), -4.0f64..4.0, 0.0f64..=6.5535);
    let ball = prop::option::of((gaussian(), 0.0f64..=655.35));
    (identity, pose, ball, (any::<bool>(), any::<bool>(), any::<bool>())).prop_map(
        |(
            (team, player, sequence, sent_at, role),
            (position, theta, heading_deviation),
            ball,
            (sees_ball, goalie, penalised),
        )| {
            TeamPacket {
                team,
                player,
                sequence,
                sent_at,
                robot_to_field: Isometry2::from_origin_and_heading(position.mean, theta),
                pose_uncertainty: PoseUncertainty {
                    position_covariance: position.covariance,
                    heading_variance: heading_deviation.powi(2),
                },
                ball: ball.map(|(position, seen_ago)| BallReport { position, seen_ago }),
                sees_ball,
                goalie,
                penalised,
                role,
            }
        },
    )
}
