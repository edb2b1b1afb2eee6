//! Speed of the physics: one step (the default parameters': two 8 ms motion frames) of the field
//! with the ball rolling among eight robots that walk (each driven a step ahead, as the match
//! drives them). A 2 x 10 min match takes about 75,000 of these steps, one after the other.

use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2, Vector2};
use cmpack_sim::physics::{FieldPhysics, PhysicsParameters};
use cmpack_sim::simulated_match::MOTION_FRAME;
use criterion::{Criterion, criterion_group, criterion_main};

fn one_step(criterion: &mut Criterion) {
    let robots: Vec<_> = (0..8)
        .map(|index| {
            let (row, column) = (f64::from(index / 4), f64::from(index % 4));
            Isometry2::new(-1.5 + column, -0.6 + 1.2 * row, 0.3 * column)
        })
        .collect();
    let parameters = PhysicsParameters::default();
    let frames = f64::from(parameters.motion_frames_per_step);
    let mut physics =
        FieldPhysics::new(&Field::default(), parameters, Point2::origin(), &robots, parameters.step_time(MOTION_FRAME));
    physics.set_ball(Point2::origin(), Vector2::new(0.8, 0.5));
    let mut tick = 0_u64;
    criterion.bench_function("physics step (16 ms), ball and 8 walking robots", |bencher| {
        bencher.iter(|| {
            tick += 1;
            for index in 0..robots.len() {
                let turn = if (tick / 500 + index as u64).is_multiple_of(2) { 0.004 } else { -0.004 } * frames;
                let ahead = physics.robot_pose(index) * Isometry2::new(0.0016 * frames, 0.0, turn);
                physics.drive_robot(index, &ahead);
            }
            physics.step();
            if tick.is_multiple_of(2_000) {
                physics.set_ball(Point2::origin(), Vector2::new(0.8, 0.5));
            }
        });
    });
}

criterion_group!(benches, one_step);
criterion_main!(benches);
