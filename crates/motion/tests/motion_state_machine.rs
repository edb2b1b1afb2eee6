//! The motion state machine reaches each requested state smoothly, finishes a kick before
//! walking again, and leaves the head where a script's end put it.

use std::sync::Arc;

use cmpack_aibo::LegGeometry;
use cmpack_motion::{
    BodyVelocity, BuiltinScript, GaitSet, MotionFrame, MotionRequest, MotionScript, MotionSettings, MotionStateKind,
    MotionStateMachine, WalkEngine, WalkSettings,
};

/// The joint-rate bound of the walk checks, radians per 8 ms frame.
const MAX_JOINT_CHANGE_PER_FRAME: f64 = 0.08;

fn machine() -> MotionStateMachine {
    let engine = WalkEngine::new(&LegGeometry::default(), GaitSet::default(), WalkSettings::default()).unwrap();
    MotionStateMachine::new(engine, MotionSettings::default()).unwrap()
}

fn largest_joint_change(before: &MotionFrame, after: &MotionFrame) -> f64 {
    let legs = (0..4).flat_map(|leg| {
        let (a, b) = (before.leg_angles[leg].to_array(), after.leg_angles[leg].to_array());
        (0..3).map(move |joint| (a[joint] - b[joint]).abs())
    });
    let head = match (before.head, after.head) {
        (Some(a), Some(b)) => [(a.tilt - b.tilt).abs(), (a.pan - b.pan).abs(), (a.roll - b.roll).abs()],
        _ => [0.0; 3],
    };
    legs.chain(head).fold(0.0, f64::max)
}

#[test]
fn walk_then_every_script_then_walk_again_without_a_joint_jump() {
    let mut machine = machine();
    let mut previous = machine.step();
    let run = |machine: &mut MotionStateMachine, frames: usize, previous: &mut MotionFrame| {
        let mut states = Vec::new();
        for _ in 0..frames {
            let frame = machine.step();
            let change = largest_joint_change(previous, &frame);
            assert!(
                change <= MAX_JOINT_CHANGE_PER_FRAME,
                "{change} rad in one frame at {} s ({:?})",
                frame.time,
                machine.state()
            );
            states.push(machine.state());
            *previous = frame;
        }
        states
    };
    for script in BuiltinScript::ALL {
        machine.request(MotionRequest::Walk(BodyVelocity::new(0.2, 0.0, 0.5)));
        assert!(run(&mut machine, 150, &mut previous).contains(&MotionStateKind::Walking));
        machine.request(MotionRequest::Play(Arc::new(MotionScript::builtin(script))));
        let states = run(&mut machine, 600, &mut previous);
        assert!(states.contains(&MotionStateKind::Playing), "{script:?} was played");
        assert_eq!(machine.state(), MotionStateKind::Standing, "{script:?} ends standing");
    }
}

#[test]
fn a_walk_request_during_a_kick_waits_for_the_kick_to_finish() {
    let mut machine = machine();
    let kick = Arc::new(MotionScript::builtin(BuiltinScript::ForwardKick));
    machine.request(MotionRequest::Play(kick.clone()));
    while machine.state() != MotionStateKind::Playing {
        machine.step();
    }
    let (script, into) = machine.playing().expect("a script plays");
    assert_eq!(script.name(), kick.name());
    assert!((0.0..0.02).contains(&into), "{into} s into the kick");
    let started = machine.step().time;
    machine.request(MotionRequest::Walk(BodyVelocity::new(0.1, 0.0, 0.0)));
    let mut walked_at = None;
    for _ in 0..500 {
        let frame = machine.step();
        if machine.state() == MotionStateKind::Walking {
            walked_at = Some(frame.time);
            break;
        }
    }
    let walked_at = walked_at.expect("the machine walks after the kick");
    assert!(walked_at - started >= kick.duration() - 0.01, "walked {walked_at} s, kick started {started} s");
}

#[test]
fn after_the_trap_the_head_stays_down_while_the_legs_ease_back_to_standing() {
    let mut machine = machine();
    machine.request(MotionRequest::Play(Arc::new(MotionScript::builtin(BuiltinScript::Trap))));
    let mut heads_after_playing = Vec::new();
    let mut played = false;
    for _ in 0..400 {
        let frame = machine.step();
        played |= machine.state() == MotionStateKind::Playing;
        if played && machine.state() == MotionStateKind::Transition {
            heads_after_playing.push(frame.head.expect("a transition drives the head").tilt);
        }
    }
    assert_eq!(machine.state(), MotionStateKind::Standing);
    assert!(!heads_after_playing.is_empty(), "the legs eased back after the trap");
    assert!(heads_after_playing.iter().all(|&tilt| (tilt + 1.35).abs() < 1e-9), "{heads_after_playing:?}");
}

#[test]
fn standing_frames_rest_on_the_ground_with_no_odometry() {
    let mut machine = machine();
    let frame = machine.step();
    assert_eq!(machine.state(), MotionStateKind::Standing);
    assert!(frame.legs_in_air.iter().all(|in_air| !in_air));
    assert_eq!(frame.odometry, Default::default());
    let standing = machine.engine().standing_posture();
    assert!(
        (frame.posture.height - standing.height).abs() < 1e-9 && (frame.posture.pitch - standing.pitch).abs() < 1e-9
    );
}
