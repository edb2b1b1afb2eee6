//! Speed of the match: one second of a 4-vs-4 match (125 motion frames, 25 rendered camera frames
//! for each of the 8 robots, every robot's whole stack) in wall time on the machine's cores, once
//! the match is in play. Budget: a 2 x 10 min match in 60 s on 2 cores, so at most 50 ms here.

use cmpack_behavior::GameState;
use cmpack_sim::simulated_match::{MOTION_FRAME, MatchSetup, SimulatedMatch};
use criterion::{BatchSize, Criterion, criterion_group, criterion_main};

/// A match of four a side a second into play (after the kick-off).
fn match_in_play() -> SimulatedMatch {
    let mut game = SimulatedMatch::new(MatchSetup::four_a_side(5)).expect("the default match");
    while game.referee().state() != GameState::Playing {
        game.step().expect("a motion frame");
    }
    let kick_off = game.time();
    game.play(kick_off + 1.0, |_| {}).expect("the match plays");
    game
}

fn one_second_of_play(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("match");
    group.sample_size(10);
    group.bench_function("one second of 4 vs 4, rendered", |bencher| {
        bencher.iter_batched_ref(
            match_in_play,
            |game| {
                for _ in 0..(1.0 / MOTION_FRAME).round() as usize {
                    game.step().expect("a motion frame");
                }
            },
            BatchSize::PerIteration,
        );
    });
    group.finish();
}

criterion_group!(benches, one_second_of_play);
criterion_main!(benches);
