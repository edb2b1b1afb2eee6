//! The cost of writing a team packet and reading it back, as a sender and a receiver do twice a
//! second each for every teammate.

use std::hint::black_box;

use cmpack_behavior::{BallReport, PoseUncertainty, Role, TeamPacket, decode, encode};
use cmpack_geometry::nalgebra::Matrix2;
use cmpack_geometry::{Gaussian2, Isometry2, Point2};
use criterion::{Criterion, criterion_group, criterion_main};

/// An attacker that sees the ball, with a correlated pose and ball.
fn attacker() -> TeamPacket {
    TeamPacket {
        team: 5,
        player: 2,
        sequence: 481,
        sent_at: 240.5,
        robot_to_field: Isometry2::new(0.82, -0.41, 2.3),
        pose_uncertainty: PoseUncertainty {
            position_covariance: Matrix2::new(0.0025, 0.0004, 0.0004, 0.0016),
            heading_variance: 0.0009,
        },
        ball: Some(BallReport {
            position: Gaussian2::with_axes(Point2::new(1.1, -0.2), 0.7, 0.06, 0.02),
            seen_ago: 0.04,
        }),
        sees_ball: true,
        goalie: false,
        penalised: false,
        role: Role::PrimaryAttacker,
    }
}

fn team_packet(criterion: &mut Criterion) {
    let packet = attacker();
    let bytes = encode(&packet);
    let mut group = criterion.benchmark_group("team_packet");
    group.bench_function("encode", |bencher| bencher.iter(|| encode(black_box(&packet))));
    group.bench_function("decode", |bencher| bencher.iter(|| decode(black_box(&bytes), black_box(5))));
    group.bench_function("encode_and_decode", |bencher| {
        bencher.iter(|| decode(&encode(black_box(&packet)), black_box(5)))
    });
    group.finish();
}

criterion_group!(benches, team_packet);
criterion_main!(benches);
