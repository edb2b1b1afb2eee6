//! Decoding an encoded packet gives it back, up to the layout's steps.

use cmpack_geometry::nalgebra::Matrix2;
use cmpack_geometry::{Isometry2, angle_difference};
use proptest::prelude::*;

use super::super::fixed_point::Spread;
use super::super::layout::{
    BALL_AGE_SECONDS_PER_STEP, CORRELATION_PER_STEP, METRES_PER_STEP, RADIANS_PER_STEP, SENT_AT_SECONDS_PER_STEP,
};
use super::super::{PoseUncertainty, TeamPacket, decode, encode};
use super::{positive_semi_definite, sample_packet, valid_packet};

/// Within half a step (and a little for the rounding of floating point).
fn within_half_a_step(error: f64, step: f64) -> bool {
    error.abs() <= step / 2.0 + 1e-9
}

/// True when `decoded`'s deviations and correlation are `sent`'s to within half a step each; the
/// correlation only where neither deviation came back 0 (then it carries nothing).
fn spread_survives(sent: &Matrix2<f64>, decoded: &Matrix2<f64>) -> bool {
    let (sent, decoded) = (Spread::of(sent), Spread::of(decoded));
    let deviations_survive = within_half_a_step(decoded.x_deviation - sent.x_deviation, METRES_PER_STEP)
        && within_half_a_step(decoded.y_deviation - sent.y_deviation, METRES_PER_STEP);
    let degenerate = decoded.x_deviation == 0.0 || decoded.y_deviation == 0.0;
    deviations_survive
        && (degenerate || within_half_a_step(decoded.correlation - sent.correlation, CORRELATION_PER_STEP))
}

/// True when `decoded` is `sent` up to the layout's steps.
fn survives(sent: &TeamPacket, decoded: &TeamPacket) -> bool {
    let exact = (sent.team, sent.player, sent.sequence, sent.sees_ball, sent.goalie, sent.role)
        == (decoded.team, decoded.player, decoded.sequence, decoded.sees_ball, decoded.goalie, decoded.role);
    let (pose, decoded_pose) = (&sent.robot_to_field, &decoded.robot_to_field);
    let pose_survives = within_half_a_step(decoded_pose.x() - pose.x(), METRES_PER_STEP)
        && within_half_a_step(decoded_pose.y() - pose.y(), METRES_PER_STEP)
        && within_half_a_step(angle_difference(decoded_pose.theta(), pose.theta()), RADIANS_PER_STEP);
    let (uncertainty, decoded_uncertainty) = (&sent.pose_uncertainty, &decoded.pose_uncertainty);
    let uncertainty_survives =
        spread_survives(&uncertainty.position_covariance, &decoded_uncertainty.position_covariance)
            && positive_semi_definite(&decoded_uncertainty.position_covariance)
            && within_half_a_step(
                decoded_uncertainty.heading_variance.sqrt() - uncertainty.heading_variance.sqrt(),
                RADIANS_PER_STEP,
            );
    let ball_survives = match (&sent.ball, &decoded.ball) {
        (None, None) => true,
        (Some(ball), Some(decoded_ball)) => {
            within_half_a_step(decoded_ball.position.mean.x - ball.position.mean.x, METRES_PER_STEP)
                && within_half_a_step(decoded_ball.position.mean.y - ball.position.mean.y, METRES_PER_STEP)
                && spread_survives(&ball.position.covariance, &decoded_ball.position.covariance)
                && positive_semi_definite(&decoded_ball.position.covariance)
                && within_half_a_step(decoded_ball.seen_ago - ball.seen_ago, BALL_AGE_SECONDS_PER_STEP)
        }
        _ => false,
    };
    exact
        && within_half_a_step(decoded.sent_at - sent.sent_at, SENT_AT_SECONDS_PER_STEP)
        && pose_survives
        && uncertainty_survives
        && ball_survives
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn every_valid_packet_survives_the_round_trip(packet in valid_packet()) {
        let decoded = decode(&encode(&packet), packet.team);
        prop_assert!(decoded.is_ok(), "{decoded:?}");
        let decoded = decoded.unwrap();
        prop_assert!(survives(&packet, &decoded), "sent {packet:?}\ndecoded {decoded:?}");
    }
}

#[test]
fn values_beyond_the_ranges_are_sent_as_the_limits() {
    let far = TeamPacket {
        sent_at: -3.0,
        robot_to_field: Isometry2::new(50.0, -50.0, 0.0),
        pose_uncertainty: PoseUncertainty {
            position_covariance: Matrix2::new(f64::NAN, 0.0, 0.0, 1e6),
            heading_variance: f64::INFINITY,
        },
        ..sample_packet()
    };
    let decoded = decode(&encode(&far), far.team).unwrap();
    assert_eq!(decoded.sent_at, 0.0);
    assert_eq!((decoded.robot_to_field.x(), decoded.robot_to_field.y()), (32.767, -32.768));
    let covariance = decoded.pose_uncertainty.position_covariance;
    assert!((covariance[(0, 0)].sqrt() - 65.535).abs() < 1e-12 && (covariance[(1, 1)].sqrt() - 65.535).abs() < 1e-12);
    assert!((decoded.pose_uncertainty.heading_variance.sqrt() - 6.5535).abs() < 1e-12);
}
