//! Neither filter ever produces a NaN or a heading outside (-pi, pi], whatever finite odometry and
//! observations it is given: steps of any length, unknown landmark ids, negative or huge ranges,
//! bearings many turns round.

use cmpack_field::Field;
use cmpack_geometry::Isometry2;
use cmpack_localization::{
    LandmarkObservation, Localizer, MotionModel, ObservationModel, Odometry, ParticleFilter, ParticleParameters, Pcbl,
    PcblParameters, Start,
};
use proptest::prelude::*;

fn observation() -> impl Strategy<Value = LandmarkObservation> {
    (0usize..12, proptest::option::of(prop_oneof![4 => -1.0f64..50.0, 1 => -1e300f64..1e300]), -10.0f64..10.0)
        .prop_map(|(landmark, range, bearing)| LandmarkObservation { landmark, range, bearing })
}

/// A length of odometry: mostly what a walk does in a step, sometimes anything a finite float holds.
fn length() -> impl Strategy<Value = f64> {
    prop_oneof![4 => -1.0f64..1.0, 1 => -1e300f64..1e300]
}

fn step() -> impl Strategy<Value = (f64, f64, f64, Vec<LandmarkObservation>)> {
    (
        length(),
        length(),
        prop_oneof![4 => -7.0f64..7.0, 1 => -1e300f64..1e300],
        proptest::collection::vec(observation(), 0..4),
    )
}

fn filters(known: bool, seed: u64) -> [Box<dyn Localizer>; 2] {
    let start = if known {
        Start::Known {
            robot_to_field: Isometry2::new(0.5, -0.2, 3.0),
            position_deviation: 1e-6,
            heading_deviation: 1e-6,
        }
    } else {
        Start::Unknown
    };
    let field = Field::default();
    let (observation_model, motion_model) = (ObservationModel::default(), MotionModel::default());
    let particles = ParticleParameters { particles: 50, ..ParticleParameters::default() };
    [
        Box::new(Pcbl::new(&field, observation_model, motion_model, PcblParameters::default(), start)),
        Box::new(ParticleFilter::new(&field, observation_model, motion_model, particles, start, seed)),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]
    #[test]
    fn no_finite_input_makes_a_nan_or_a_heading_out_of_range(
        known in proptest::bool::ANY, seed in 0u64..1000, steps in proptest::collection::vec(step(), 1..30),
    ) {
        for mut filter in filters(known, seed) {
            for (dx, dy, dtheta, observations) in &steps {
                filter.motion_update(&Odometry::new(*dx, *dy, *dtheta));
                filter.sensor_update(observations);
                let estimate = filter.estimate();
                prop_assert!(estimate.position.is_finite(), "{:?}", estimate);
                prop_assert!(estimate.heading_variance.is_finite() && estimate.heading_variance >= 0.0);
                prop_assert!(estimate.heading > -std::f64::consts::PI && estimate.heading <= std::f64::consts::PI);
            }
        }
    }
}
