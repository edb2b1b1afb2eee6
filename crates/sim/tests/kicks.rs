//! A robot's kicks move the ball: its motion system plays the kick script, and at the script's
//! moment of contact the paws (or the head) meet a ball in front and send it the script's way. Its
//! trap closes on a ball in front and holds it until a kick sends it off.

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

const STEP: f64 = 0.008;

/// A robot at rest with the ball `ahead` metres in front of it (and `left` to the side), both in
/// the physics, the robot told to play `script`.
fn robot_before_the_ball(script: BuiltinScript, ahead: f64, left: f64) -> (SimulatedRobot, FieldPhysics) {
    let robot_to_field = Isometry2::<Robot, FieldFrame>::new(0.0, 0.0, 0.4);
    let mut robot = SimulatedRobot::new(robot_to_field, WalkSlip { deviation: 0.0, ..WalkSlip::default() }).unwrap();
    let ball = robot_to_field * Point2::new(ahead, left);
    let physics = FieldPhysics::new(&Field::default(), PhysicsParameters::default(), ball, &[robot_to_field], STEP);
    let head = robot.head();
    robot.apply(&Actions { motion: MotionRequest::Play(Arc::new(MotionScript::builtin(script))), head, message: None });
    (robot, physics)
}

/// Plays `kick` with the ball `ahead` metres in front (and `left` to the side); the ball's speed and
/// direction (field frame) once the strike came, if it met the ball.
fn kick_the_ball(kick: BuiltinScript, ahead: f64, left: f64) -> Option<(f64, f64)> {
    let field = Field::default();
    let (mut robot, mut physics) = robot_before_the_ball(kick, ahead, left);
    let mut rng = Pcg64Mcg::seed_from_u64(1);
    let head = robot.head();
    for tick in 1..400 {
        let step = robot.step(f64::from(tick) * STEP, &field, &mut rng).unwrap();
        robot.apply(&Actions { motion: MotionRequest::Stand, head, message: None });
        if let Some(contact) = step.strike {
            if !physics.strike(0, &contact) {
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

/// Plays the trap with the ball `ahead` metres in front; the physics and the robot once the trap
/// closed, and whether it caught the ball.
fn trap_the_ball(ahead: f64) -> (SimulatedRobot, FieldPhysics, bool) {
    let field = Field::default();
    let (mut robot, mut physics) = robot_before_the_ball(BuiltinScript::Trap, ahead, 0.0);
    let mut rng = Pcg64Mcg::seed_from_u64(2);
    let head = robot.head();
    for tick in 1..200 {
        let step = robot.step(f64::from(tick) * STEP, &field, &mut rng).unwrap();
        robot.apply(&Actions { motion: MotionRequest::Stand, head, message: None });
        if step.catch {
            let caught = physics.catch(0);
            return (robot, physics, caught);
        }
        physics.step();
    }
    panic!("the trap never closed");
}

#[test]
fn the_trap_holds_a_ball_in_front_as_the_robot_turns_until_a_kick_sends_it_off() {
    let field = Field::default();
    assert!(!trap_the_ball(0.4).2, "a ball 0.4 m ahead is out of the trap's reach");
    let (mut robot, mut physics, caught) = trap_the_ball(0.12);
    assert!(caught && physics.holder() == Some(0));
    let chin = Point2::<Robot>::new(physics.parameters().robot_front + field.ball.radius(), 0.0);
    for tick in 0..125 {
        let turned = physics.robot_pose(0) * Isometry2::new(0.0, 0.0, 0.01);
        physics.drive_robot(0, &turned);
        physics.step();
        if tick % 25 == 0 {
            let held = physics.robot_pose(0) * chin;
            assert!(physics.ball_position().distance(&held) < 1e-9, "the held ball is under the chin");
        }
    }
    let facing = physics.robot_pose(0).theta();
    assert!(angle_difference(facing, 0.4 + 1.25).abs() < 0.01, "the robot turned with the ball: {facing}");
    robot.place(physics.robot_pose(0));
    let head = robot.head();
    let kick = Arc::new(MotionScript::builtin(BuiltinScript::ForwardKick));
    robot.apply(&Actions { motion: MotionRequest::Play(kick), head, message: None });
    let mut rng = Pcg64Mcg::seed_from_u64(3);
    let contact = (1..400)
        .find_map(|tick| robot.step(f64::from(tick) * STEP, &field, &mut rng).unwrap().strike)
        .expect("the kick struck");
    assert!(physics.strike(0, &contact));
    assert_eq!(physics.holder(), None);
    let velocity = physics.ball_velocity();
    assert!((velocity.norm() - 1.6).abs() < 1e-6 && angle_difference(velocity.angle(), facing).abs() < 1e-6);
    physics.step();
    assert!(physics.ball_position().distance(&(physics.robot_pose(0) * chin)) > 0.005, "the ball left");
}
