//! The cost of one update of each filter: PCBL's budget is 2 us for a sensor update.
//! A converged filter near a pose it keeps seeing, so that every update does the whole work.

use std::hint::black_box;

use cmpack_field::Field;
use cmpack_geometry::Isometry2;
use cmpack_localization::{
    LandmarkMap, LandmarkObservation, Localizer, MotionModel, ObservationModel, Odometry, ParticleFilter,
    ParticleParameters, Pcbl, PcblParameters, Start,
};
use criterion::{Criterion, criterion_group, criterion_main};

fn observations(names: &[&str]) -> Vec<LandmarkObservation> {
    let field = Field::default();
    let map = LandmarkMap::from_field(&field);
    let robot = Isometry2::<cmpack_geometry::frames::Robot, cmpack_geometry::frames::Field>::new(-0.4, -0.3, 0.6);
    names
        .iter()
        .map(|name| {
            let id = map.find(name).unwrap();
            let in_robot = robot.inverse_transform(map.get(id).unwrap().position).coords();
            LandmarkObservation { landmark: id, range: Some(in_robot.norm() * 1.01), bearing: in_robot.angle() + 0.002 }
        })
        .collect()
}

fn start() -> Start {
    Start::Known { robot_to_field: Isometry2::new(-0.4, -0.3, 0.6), position_deviation: 0.05, heading_deviation: 0.05 }
}

fn updates(criterion: &mut Criterion) {
    let field = Field::default();
    let one = observations(&["attacked-left"]);
    let two = observations(&["attacked-left", "attacked-goal-left-edge"]);
    let step = Odometry::new(0.0016, 0.0002, 0.004);
    let pcbl =
        Pcbl::new(&field, ObservationModel::default(), MotionModel::default(), PcblParameters::default(), start());
    let mut group = criterion.benchmark_group("pcbl");
    for (name, frame) in [("sensor_update_one_landmark", &one), ("sensor_update_two_landmarks", &two)] {
        group.bench_function(name, |bencher| {
            bencher.iter_batched_ref(
                || pcbl.clone(),
                |filter| filter.sensor_update(black_box(frame)),
                criterion::BatchSize::SmallInput,
            )
        });
    }
    group.bench_function("odometry_update", |bencher| {
        bencher.iter_batched_ref(
            || pcbl.clone(),
            |filter| filter.motion_update(black_box(&step)),
            criterion::BatchSize::SmallInput,
        )
    });
    group.finish();
    let particles = ParticleFilter::new(
        &field,
        ObservationModel::default(),
        MotionModel::default(),
        ParticleParameters::default(),
        start(),
        1,
    );
    let mut group = criterion.benchmark_group("particles_500");
    group.bench_function("sensor_update_one_landmark", |bencher| {
        bencher.iter_batched_ref(
            || particles.clone(),
            |filter| filter.sensor_update(black_box(&one)),
            criterion::BatchSize::SmallInput,
        )
    });
    group.bench_function("odometry_update", |bencher| {
        bencher.iter_batched_ref(
            || particles.clone(),
            |filter| filter.motion_update(black_box(&step)),
            criterion::BatchSize::SmallInput,
        )
    });
    group.finish();
}

criterion_group!(benches, updates);
criterion_main!(benches);
