//! A robot's kicks move the ball: its motion system plays the kick script, and at the script's
//! moment of contact the paws (or the head) meet a ball in front and send it the script's way.

use std::sync::Arc;

use cmpack_agent::Actions;
use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2, angle_difference};
use cmpack_motion::{BuiltinScript, MotionRequest, MotionScript};
use cmpack_sim::physics::{FieldPhysics, PhysicsParameters};
use cmpack_sim::{SimulatedRobot, WalkSlip};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// Plays `kick` with the ball `ahead` metres in front (and `left` to the side); the ball's speed and
/// direction (field frame) once the strike came, if it met the ball.
fn kick_the_ball(kick: BuiltinScript, ahead: f64, left: f64) -> Option<(f64, f64)> {
    let field = Field::default();
    let robot_to_field = Isometry2::<Robot, FieldFrame>::new(0.0, 0.0, 0.4);
    let mut robot = SimulatedRobot::new(robot_to_field, WalkSlip { deviation: 0.0, ..WalkSlip::default() }).unwrap();
    let ball = robot_to_field * Point2::new(ahead, left);
    let mut physics = FieldPhysics::new(&field, PhysicsParameters::default(), ball, &[], 0.008);
    let mut rng = Pcg64Mcg::seed_from_u64(1);
    let head = robot.head();
    robot.apply(&Actions { motion: MotionRequest::Play(Arc::new(MotionScript::builtin(kick))), head, message: None });
    for tick in 1..400 {
        let step = robot.step(f64::from(tick) * 0.008, &field, &mut rng).unwrap();
        robot.apply(&Actions { motion: MotionRequest::Stand, head, message: None });
        if let Some(contact) = step.strike {
            if !physics.strike(&contact, &robot.robot_to_field()) {
                return None;
            }
            let velocity = physics.ball_velocity();
            return Some((velocity.norm(), velocity.angle()));
        }
        physics.step();
    }
    panic!("{} never struck", kick.name());
}

#[test]
fn the_forward_kick_sends_a_ball_in_front_straight_ahead_and_misses_one_far_away() {
    let (speed, direction) = kick_the_ball(BuiltinScript::ForwardKick, 0.12, 0.0).expect("the paws met the ball");
    assert!((speed - 1.6).abs() < 1e-6 && angle_difference(direction, 0.4).abs() < 1e-6, "{speed} {direction}");
    assert_eq!(kick_the_ball(BuiltinScript::ForwardKick, 0.6, 0.0), None);
}

#[test]
fn the_side_kicks_and_the_head_kick_send_the_ball_sideways() {
    let (_, left) = kick_the_ball(BuiltinScript::SideKickLeft, 0.0, 0.13).expect("the left paw met the ball");
    assert!(angle_difference(left, 0.4 + std::f64::consts::FRAC_PI_2).abs() < 1e-3, "{left}");
    let (_, right) = kick_the_ball(BuiltinScript::SideKickRight, 0.0, -0.13).expect("the right paw met the ball");
    assert!(angle_difference(right, 0.4 - std::f64::consts::FRAC_PI_2).abs() < 1e-3, "{right}");
    let (speed, _) = kick_the_ball(BuiltinScript::HeadKick, 0.1, 0.0).expect("the head met the ball");
    assert!((speed - 0.8).abs() < 1e-6);
}
