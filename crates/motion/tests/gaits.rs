//! Every shipped gait walks within reach and limits, and a walk comes back to rest on the
//! neutral points when asked to stop.

use cmpack_aibo::LegGeometry;
use cmpack_motion::{
    BodyPosture, BodyVelocity, BuiltinGait, GaitSet, TraceRecorder, TraceSummary, WalkEngine, WalkParameters,
    WalkSettings,
};
use nalgebra::Vector3;

/// The joint-rate bound of the trot checks, radians per 8 ms frame.
const MAX_JOINT_CHANGE_PER_FRAME: f64 = 0.08;

fn engine_on(gait: BuiltinGait) -> WalkEngine {
    let parameters = WalkParameters::builtin(gait);
    let gaits = GaitSet { normal: parameters, large_rotation: parameters };
    WalkEngine::new(&LegGeometry::default(), gaits, WalkSettings::default()).unwrap()
}

#[test]
fn crawl_and_pace_walk_forward_and_turn_within_reach() {
    // The crawl keeps each paw in the air for a fifth of the cycle, so its paws must swing more
    // than twice as fast as the trot's for the same body speed: it is the slow gait.
    for (gait, speed) in [(BuiltinGait::Crawl, 0.5), (BuiltinGait::Pace, 1.0), (BuiltinGait::LargeRotation, 1.0)] {
        for velocity in
            [BodyVelocity::new(0.1, 0.0, 0.0), BodyVelocity::new(0.0, 0.05, 0.5)].map(|full| full.scaled(speed))
        {
            let mut engine = engine_on(gait);
            engine.request(velocity);
            let mut recorder = TraceRecorder::new(engine.kinematics().clone());
            for _ in 0..500 {
                let frame = engine.step();
                assert!(
                    frame.unreachable.iter().all(Option::is_none),
                    "{gait:?} {velocity:?}: {:?}",
                    frame.unreachable
                );
                recorder.record(&frame);
            }
            let summary = TraceSummary::of(recorder.rows(), velocity, 1, 0.005);
            assert!(summary.max_joint_change_per_frame <= MAX_JOINT_CHANGE_PER_FRAME, "{gait:?}: {summary:?}");
            assert!(summary.max_stance_slip < 0.002 && summary.min_paw_height > -1e-9, "{gait:?}: {summary:?}");
        }
    }
}

#[test]
fn a_stopped_walk_settles_with_every_paw_on_its_neutral_point() {
    let mut engine = engine_on(BuiltinGait::Trot);
    engine.request(BodyVelocity::new(0.2, 0.1, 0.5));
    for _ in 0..250 {
        engine.step();
    }
    assert!(!engine.is_settled());
    engine.request(BodyVelocity::ZERO);
    let mut frames = 0;
    while !engine.is_settled() {
        engine.step();
        frames += 1;
        assert!(frames < 250, "the walk settles within two seconds of stopping");
    }
    let trot = WalkParameters::builtin(BuiltinGait::Trot);
    let posture = BodyPosture { height: trot.body_height, pitch: trot.body_angle };
    for (index, kinematics) in engine.kinematics().iter().enumerate() {
        let paw = posture.body_to_level(kinematics.paw_in_body(engine.leg_angles()[index]));
        let neutral = Vector3::from(trot.legs()[index].neutral);
        assert!((paw - neutral).norm() < 1e-3, "{:?}: {paw:?} vs {neutral:?}", kinematics.leg());
    }
}
