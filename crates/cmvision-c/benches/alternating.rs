//! The C baseline and `cmpack-vision` timed in turn, batch after batch in one process, on each of
//! the four real ERS-7 frames with `7general.tm` + `default.col`; prints a table of each one's
//! least time a frame and their ratio. On a machine whose speed drifts from minute to minute the
//! two see the same minutes, and the least of many batches is the figure such drift disturbs
//! least. `cargo bench -p cmpack-cmvision-c --bench alternating`, with `CMPACK_INSTRUCTION_SET`
//! set to `portable`, `avx2` or `avx512` to time one level (the best this processor has
//! otherwise); criterion's side-by-side figures are the `against_c` bench.

#[path = "../../vision/tests/shared_data/mod.rs"]
mod shared_data;

use std::hint::black_box;
use std::time::Instant;

use cmpack_cmvision_c::CmvisionC;
use cmpack_vision::{ColorSegmenter, Segmentation, SegmenterOptions, YuvImage};

/// Batches per round and frame, each timing both.
const BATCHES: usize = 100;
/// Frames a batch segments with cmpack (about 2.5 ms).
const CMPACK_FRAMES: usize = 50;
/// Frames a batch segments with the C baseline (about as long).
const C_FRAMES: usize = 20;
/// Rounds over the four frames; each frame's least over all of them is reported.
const ROUNDS: usize = 4;

/// The time of one call of `run`, in microseconds, over a batch of `frames` calls.
fn micros_a_frame(frames: usize, mut run: impl FnMut()) -> f64 {
    let start = Instant::now();
    for _ in 0..frames {
        run();
    }
    start.elapsed().as_secs_f64() * 1e6 / frames as f64
}

fn main() {
    let Some(directory) = shared_data::aibo_data_dir("alternating benchmark") else { return };
    let (table, classes) = shared_data::general_table_and_classes(&directory);
    let segmenter = ColorSegmenter::new(table, classes, SegmenterOptions::default());
    let mut baseline = CmvisionC::new(&segmenter).unwrap();
    let frames: Vec<YuvImage> = shared_data::read_frames(&directory);
    let mut segmentation = Segmentation::new();
    let mut least = [[f64::INFINITY; 2]; shared_data::FRAMES.len()];
    for round in 1..=ROUNDS {
        for (frame, least) in frames.iter().zip(&mut least) {
            for _ in 0..BATCHES {
                let cmpack = micros_a_frame(CMPACK_FRAMES, || segmenter.segment(black_box(frame), &mut segmentation));
                let c = micros_a_frame(C_FRAMES, || baseline.segment(black_box(frame)).unwrap());
                least[0] = least[0].min(cmpack);
                least[1] = least[1].min(c);
            }
        }
        eprintln!("round {round} of {ROUNDS} done");
    }
    println!("instruction set: {}", segmenter.instruction_set());
    println!("| frame | runs | cmpack | C baseline | ratio |");
    println!("| --- | ---: | ---: | ---: | ---: |");
    for ((name, frame), [cmpack, c]) in shared_data::FRAMES.iter().zip(&frames).zip(least) {
        segmenter.segment(frame, &mut segmentation);
        let runs = segmentation.runs().len();
        println!("| {name} | {runs} | {cmpack:.1} us | {c:.1} us | {:.2}x |", c / cmpack);
    }
}
