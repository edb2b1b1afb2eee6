//! The cost of positioning by potential fields: one evaluation of each supporter's potential, and
//! one whole descent from a start across the field to its local minimum.

use std::hint::black_box;

use cmpack_behavior::potential_fields::{PotentialParameters, PotentialScene, SupporterPotential, SupporterRole};
use cmpack_field::Field;
use cmpack_geometry::Point2;
use criterion::{Criterion, criterion_group, criterion_main};

fn potential_fields(criterion: &mut Criterion) {
    let scene = PotentialScene::new(
        &Field::default(),
        Point2::new(0.5, 0.6),
        Some(Point2::new(0.35, 0.6)),
        vec![Point2::new(-1.2, -0.4)],
    )
    .expect("the bench's scene is on the carpet");
    let parameters = PotentialParameters::default();
    let mut group = criterion.benchmark_group("potential_fields");
    for role in SupporterRole::ALL {
        let potential = SupporterPotential { role, parameters: &parameters, scene: &scene };
        let point = Point2::new(0.9, -0.2);
        group.bench_function(format!("{}_evaluation", role.name()), |bencher| {
            bencher.iter(|| black_box(potential.at(black_box(point))))
        });
        let start = Point2::new(-0.2, 1.0);
        group.bench_function(format!("{}_descent", role.name()), |bencher| {
            bencher.iter(|| black_box(potential.descend_from(black_box(start)).end_point()))
        });
    }
    group.finish();
}

criterion_group!(benches, potential_fields);
criterion_main!(benches);
