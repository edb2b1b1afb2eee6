//! Speed of the match: one second of a 4-vs-4 match (125 motion frames, every robot's whole
//! stack) in wall time, the robots stepped on one thread per core, once the match is in play.
//! Budgets: a 2 x 10 min match in 60 s on 2 cores with rendered perception (25 camera frames a
//! robot here), so at most 50 ms a second, and in 3 s with modelled perception, 2.5 ms a second.

use cmpack_behavior::GameState;
use cmpack_sim::simulated_match::{MOTION_FRAME, MatchSetup, Perception, SimulatedMatch};
use criterion::{BatchSize, Criterion, criterion_group, criterion_main};

/// A match of four a side with `perception` a second into play (after the kick-off), on one
/// thread per core.
fn match_in_play(perception: Perception) -> SimulatedMatch {
    let mut setup = MatchSetup::four_a_side(5);
    setup.perception = perception;
    let mut game = SimulatedMatch::new(setup).expect("the default match");
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    game.set_threads(cores).expect("the robots' threads");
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
    for (name, perception) in [("rendered", Perception::Rendered), ("modelled", Perception::modelled())] {
        group.bench_function(format!("one second of 4 vs 4, {name}"), |bencher| {
            bencher.iter_batched_ref(
                || match_in_play(perception),
                |game| {
                    for _ in 0..(1.0 / MOTION_FRAME).round() as usize {
                        game.step().expect("a motion frame");
                    }
                },
                BatchSize::PerIteration,
            );
        });
    }
    group.finish();
}

criterion_group!(benches, one_second_of_play);
criterion_main!(benches);
