//! Speed budgets of the motion crate: closed-form IK solutions per second, and one walk-engine frame.

use std::hint::black_box;

use cmpack_aibo::LegGeometry;
use cmpack_motion::{BodyVelocity, GaitSet, IkWorkload, LegKinematics, WalkEngine, WalkSettings};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

fn inverse_kinematics(criterion: &mut Criterion) {
    let workload = IkWorkload::new(&LegGeometry::default(), 12);
    let mut group = criterion.benchmark_group("ik");
    group.throughput(Throughput::Elements(workload.solutions_per_pass() as u64));
    group.bench_function("workspace_lattice_all_legs", |bencher| bencher.iter(|| black_box(workload.solve_pass())));
    let walking = walking_targets();
    group.throughput(Throughput::Elements(walking.solutions_per_pass() as u64));
    group.bench_function("trot_targets_all_legs", |bencher| bencher.iter(|| black_box(walking.solve_pass())));
    group.finish();
}

/// The paw targets the walk engine solves for while trotting forward, sideways and turning
/// (recovered by FK from its output angles), per leg in frame order.
fn walking_targets() -> IkWorkload {
    let geometry = LegGeometry::default();
    let mut targets: [Vec<_>; 4] = Default::default();
    for velocity in
        [BodyVelocity::new(0.2, 0.0, 0.0), BodyVelocity::new(0.0, 0.17, 0.0), BodyVelocity::new(0.05, 0.0, 2.0)]
    {
        let mut engine = WalkEngine::new(&geometry, GaitSet::default(), WalkSettings::default())
            .expect("the shipped trot stands within reach");
        engine.request(velocity);
        for _ in 0..500 {
            let frame = engine.step();
            for (index, kinematics) in engine.kinematics().iter().enumerate() {
                targets[index].push(kinematics.paw_in_body(frame.leg_angles[index]));
            }
        }
    }
    IkWorkload::from_targets(LegKinematics::all(&geometry).into_iter().zip(targets).collect())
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
