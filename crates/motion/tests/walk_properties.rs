//! Whatever sequence of velocities behaviour asks for, the walk keeps its paws within reach and
//! on (never under) the ground, does not slip, and moves its joints at a plausible rate.

use cmpack_aibo::LegGeometry;
use cmpack_motion::{BodyVelocity, GaitSet, TraceRecorder, TraceSummary, WalkEngine, WalkSettings};
use proptest::prelude::*;

/// The trot checks' joint-rate bound, radians per 8 ms frame.
const MAX_JOINT_CHANGE_PER_FRAME: f64 = 0.08;
/// The stance slip bound, metres.
const MAX_STANCE_SLIP: f64 = 0.002;
/// Frames each request is held for (0.6 s).
const FRAMES_PER_REQUEST: usize = 75;

fn velocity_strategy() -> impl Strategy<Value = BodyVelocity> {
    (-0.25f64..0.25, -0.2f64..0.2, -2.5f64..2.5)
        .prop_map(|(forward, sideways, turn)| BodyVelocity::new(forward, sideways, turn))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn any_request_sequence_walks_within_reach_and_limits(requests in prop::collection::vec(velocity_strategy(), 1..5)) {
        let geometry = LegGeometry::default();
        let mut engine = WalkEngine::new(&geometry, GaitSet::default(), WalkSettings::default()).unwrap();
        let mut recorder = TraceRecorder::new(engine.kinematics().clone());
        for request in requests {
            engine.request(request);
            for _ in 0..FRAMES_PER_REQUEST {
                let frame = engine.step();
                prop_assert!(frame.unreachable.iter().all(Option::is_none), "{:?}", frame.unreachable);
                for (kinematics, angles) in engine.kinematics().iter().zip(frame.leg_angles) {
                    prop_assert!(kinematics.within_limits(angles));
                }
                recorder.record(&frame);
            }
        }
        let summary = TraceSummary::of(recorder.rows(), BodyVelocity::ZERO, 1, 0.0);
        prop_assert!(summary.max_stance_slip < MAX_STANCE_SLIP, "{summary:?}");
        prop_assert!(summary.max_joint_change_per_frame <= MAX_JOINT_CHANGE_PER_FRAME, "{summary:?}");
        prop_assert!(summary.min_paw_height >= -1e-9, "{summary:?}");
    }
}
