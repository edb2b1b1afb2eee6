//! The robot frame's odometry: the walk engine reports how the body's level frame (on the ground
//! under the body centre) moved; localization and the world model keep the robot frame (on the
//! ground under the base of the neck), which sits ahead of it by the neck's offset at the body's pitch.

use cmpack_aibo::HeadGeometry;
use cmpack_geometry::Isometry2;
use cmpack_geometry::frames::{Body, Robot};

/// How far ahead of the body centre the base of the neck is on the ground, metres, for a body
/// pitched by `pitch` (positive nose down): `(R_y(pitch) * body_centre_to_neck).x`.
pub fn neck_ahead_of_body_centre(head: &HeadGeometry, pitch: f64) -> f64 {
    // The first row of R_y(pitch) is (cos, 0, sin).
    let [x, _, z] = head.body_centre_to_neck;
    let (sin, cos) = pitch.sin_cos();
    cos * x + sin * z
}

/// The robot frame at the end of a motion frame in the robot frame at its start, from the body's
/// level frame's motion and the neck's offsets ahead of the body centre before and after.
pub fn robot_odometry(
    body_odometry: &Isometry2<Body, Body>,
    neck_ahead_before: f64,
    neck_ahead_after: f64,
) -> Isometry2<Robot, Robot> {
    let robot_to_body_before = Isometry2::<Robot, Body>::new(neck_ahead_before, 0.0, 0.0);
    let robot_to_body_after = Isometry2::<Robot, Body>::new(neck_ahead_after, 0.0, 0.0);
    robot_to_body_before.inverse() * *body_odometry * robot_to_body_after
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn turning_on_the_spot_swings_the_neck_round_the_body_centre() {
        let head = HeadGeometry::default();
        let ahead = neck_ahead_of_body_centre(&head, 0.0);
        assert!((ahead - 0.075).abs() < 1e-12);
        assert!(neck_ahead_of_body_centre(&head, 0.1) > ahead, "a nose-down body brings the raised neck forward");
        let quarter = std::f64::consts::FRAC_PI_2;
        let turn = robot_odometry(&Isometry2::new(0.0, 0.0, quarter), ahead, ahead);
        assert!((turn.x() + ahead).abs() < 1e-12 && (turn.y() - ahead).abs() < 1e-12, "{turn:?}");
        assert!((turn.theta() - quarter).abs() < 1e-12);
        let straight = robot_odometry(&Isometry2::new(0.01, 0.0, 0.0), ahead, ahead);
        assert!((straight.x() - 0.01).abs() < 1e-15 && straight.y().abs() < 1e-15);
    }
}
