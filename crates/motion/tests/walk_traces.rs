//! The walk engine's must-show checks on traces of trot at full forward speed, sideways and
//! turning: paws on the ground do not slip, the body reaches the requested velocity within 1 s,
//! joints move at a plausible rate, and no paw goes below the ground.

use cmpack_aibo::LegGeometry;
use cmpack_motion::{BodyVelocity, GaitSet, TraceRecorder, TraceSummary, WalkEngine, WalkSettings};

/// Longest slip of a paw on the ground over its stance, metres (the 2 mm).
const MAX_STANCE_SLIP: f64 = 0.002;
/// The body must reach the requested velocity within this, seconds.
const MAX_TIME_TO_VELOCITY: f64 = 1.0;
/// A joint of the ERS-210 turns at no more than about 10 rad/s: 0.08 rad per 8 ms frame.
const MAX_JOINT_CHANGE_PER_FRAME: f64 = 0.08;
/// The trot has no sway, so the body's velocity is measured frame to frame.
const VELOCITY_WINDOW_FRAMES: usize = 1;
/// Velocity match tolerance per component (m/s or rad/s).
const VELOCITY_TOLERANCE: f64 = 0.005;
/// Paws may touch the ground but not go under it (rounding only), metres.
const GROUND_SLACK: f64 = 1e-9;

fn walk(velocity: BodyVelocity, seconds: f64) -> (TraceSummary, usize) {
    let geometry = LegGeometry::default();
    let mut engine = WalkEngine::new(&geometry, GaitSet::default(), WalkSettings::default()).unwrap();
    engine.request(velocity);
    let mut recorder = TraceRecorder::new(engine.kinematics().clone());
    let mut unreachable = 0;
    let frames = (seconds / engine.settings().frame_period).round() as usize;
    for _ in 0..frames {
        let frame = engine.step();
        unreachable += frame.unreachable.iter().flatten().count();
        recorder.record(&frame);
    }
    (TraceSummary::of(recorder.rows(), velocity, VELOCITY_WINDOW_FRAMES, VELOCITY_TOLERANCE), unreachable)
}

fn check(velocity: BodyVelocity) {
    let (summary, unreachable) = walk(velocity, 4.0);
    println!("{velocity:?}: {summary:?}");
    assert_eq!(unreachable, 0, "every target must be reachable");
    assert!(summary.max_stance_slip < MAX_STANCE_SLIP, "{summary:?}");
    let reached = summary.time_to_velocity.expect("the body reaches the requested velocity");
    assert!(reached <= MAX_TIME_TO_VELOCITY, "{summary:?}");
    assert!(summary.max_joint_change_per_frame <= MAX_JOINT_CHANGE_PER_FRAME, "{summary:?}");
    assert!(summary.min_paw_height >= -GROUND_SLACK, "{summary:?}");
}

#[test]
fn trot_at_full_forward_speed() {
    check(BodyVelocity::new(0.2, 0.0, 0.0));
}

#[test]
fn trot_at_full_backward_speed() {
    check(BodyVelocity::new(-0.2, 0.0, 0.0));
}

#[test]
fn trot_sideways_at_full_speed() {
    check(BodyVelocity::new(0.0, 0.17, 0.0));
    check(BodyVelocity::new(0.0, -0.17, 0.0));
}

#[test]
fn trot_turning_at_full_rate() {
    check(BodyVelocity::new(0.0, 0.0, 2.1));
    check(BodyVelocity::new(0.0, 0.0, -2.1));
}

#[test]
fn trot_walking_and_turning_together() {
    check(BodyVelocity::new(0.12, 0.05, 1.0).limited(&WalkSettings::default()));
}

#[test]
fn switching_between_the_trot_and_the_large_rotation_set_mid_walk_stays_smooth() {
    let geometry = LegGeometry::default();
    let mut engine = WalkEngine::new(&geometry, GaitSet::default(), WalkSettings::default()).unwrap();
    let mut recorder = TraceRecorder::new(engine.kinematics().clone());
    for velocity in
        [BodyVelocity::new(0.2, 0.0, 0.0), BodyVelocity::new(0.0, 0.0, 2.1), BodyVelocity::new(0.0, 0.17, 0.0)]
    {
        engine.request(velocity);
        for _ in 0..250 {
            let frame = engine.step();
            assert!(frame.unreachable.iter().all(Option::is_none), "{:?}", frame.unreachable);
            recorder.record(&frame);
        }
    }
    let summary = TraceSummary::of(recorder.rows(), BodyVelocity::ZERO, 1, VELOCITY_TOLERANCE);
    assert!(summary.max_stance_slip < MAX_STANCE_SLIP, "{summary:?}");
    assert!(summary.max_joint_change_per_frame <= MAX_JOINT_CHANGE_PER_FRAME, "{summary:?}");
    assert!(summary.min_paw_height >= -GROUND_SLACK, "{summary:?}");
}
