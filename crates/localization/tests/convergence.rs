//! Both filters find a robot from an unknown start, and find it again after it is carried off.

mod synthetic_world;

use cmpack_field::Field;
use cmpack_localization::{
    Localizer, MotionModel, ObservationModel, ParticleFilter, ParticleParameters, Pcbl, PcblParameters, Start,
};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

fn pcbl() -> Pcbl {
    Pcbl::new(
        &Field::default(),
        ObservationModel::default(),
        MotionModel::default(),
        PcblParameters::default(),
        Start::Unknown,
    )
}

fn particles(seed: u64) -> ParticleFilter {
    let parameters = ParticleParameters::default();
    ParticleFilter::new(
        &Field::default(),
        ObservationModel::default(),
        MotionModel::default(),
        parameters,
        Start::Unknown,
        seed,
    )
}

#[test]
fn from_an_unknown_start_both_filters_find_the_robot_within_five_seconds() {
    let mut rng = Pcg64Mcg::seed_from_u64(3);
    for seed in 0..8 {
        let truth = synthetic_world::random_pose(&mut rng);
        let filters: [(&str, Box<dyn Localizer>); 2] =
            [("pcbl", Box::new(pcbl())), ("particles", Box::new(particles(seed)))];
        for (name, mut filter) in filters {
            let (position_error, heading_error) = synthetic_world::stand_and_look(filter.as_mut(), &truth, 5.0, seed);
            assert!(
                position_error < 0.1 && heading_error < 0.1,
                "{name}, seed {seed}, truth {truth:?}: {position_error} m, {heading_error} rad off"
            );
        }
    }
}

#[test]
fn after_a_kidnap_both_filters_find_the_robot_again() {
    let mut rng = Pcg64Mcg::seed_from_u64(11);
    for seed in 0..6 {
        let (first, second) = (synthetic_world::random_pose(&mut rng), synthetic_world::random_pose(&mut rng));
        let filters: [(&str, Box<dyn Localizer>); 2] =
            [("pcbl", Box::new(pcbl())), ("particles", Box::new(particles(seed)))];
        for (name, mut filter) in filters {
            synthetic_world::stand_and_look(filter.as_mut(), &first, 5.0, seed);
            let (position_error, heading_error) =
                synthetic_world::stand_and_look(filter.as_mut(), &second, 5.0, seed + 100);
            assert!(
                position_error < 0.1 && heading_error < 0.1,
                "{name}, seed {seed}, moved {first:?} -> {second:?}: {position_error} m, {heading_error} rad off"
            );
        }
    }
}
