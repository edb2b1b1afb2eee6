//! Speed budgets of the motion crate: closed-form IK solutions per second, and one walk-engine frame.

use std::hint::black_box;

use cmpack_aibo::{Leg, LegGeometry};
use cmpack_motion::{BodyVelocity, GaitSet, LegAngles, LegKinematics, WalkEngine, WalkSettings, workspace_samples};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

fn inverse_kinematics(criterion: &mut Criterion) {
    let geometry = LegGeometry::default();
    let legs: Vec<_> = Leg::ALL
        .iter()
        .map(|&leg| {
            let kinematics = LegKinematics::new(leg, &geometry);
            let targets: Vec<_> = workspace_samples(&kinematics, 12).into_iter().map(|(_, paw)| paw).collect();
            (kinematics, targets)
        })
        .collect();
    let solutions: usize = legs.iter().map(|(_, targets)| targets.len()).sum();
    let mut group = criterion.benchmark_group("ik");
    group.throughput(Throughput::Elements(solutions as u64));
    group.bench_function("workspace_lattice_all_legs", |bencher| {
        bencher.iter(|| {
            for (kinematics, targets) in &legs {
                let mut near = LegAngles::default();
                for target in targets {
                    if let Ok(angles) = kinematics.inverse(black_box(*target), near) {
                        near = angles;
                    }
                }
                black_box(near);
            }
        })
    });
    group.finish();
}

fn walk_engine_frame(criterion: &mut Criterion) {
    let mut engine = WalkEngine::new(&LegGeometry::default(), GaitSet::default(), WalkSettings::default())
        .expect("the shipped trot stands within reach");
    engine.request(BodyVelocity::new(0.15, 0.05, 0.8));
    criterion.bench_function("walk_engine/one_frame_trot_walking_and_turning", |bencher| {
        bencher.iter(|| black_box(engine.step()))
    });
}

criterion_group!(benches, inverse_kinematics, walk_engine_frame);
criterion_main!(benches);
