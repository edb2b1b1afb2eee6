//! The whole low-level pipeline (table lookup to merged, sorted regions) per frame, on one core:
//! on the four real ERS-7 frames with `7general.tm` + `default.col` (each repeated, and the four in
//! turn), and on frames of growing size tiled from a real frame, so that cost per pixel can be
//! compared across sizes.

#[path = "../tests/shared_data/mod.rs"]
mod shared_data;

use std::hint::black_box;

use cmpack_vision::{ColorSegmenter, Segmentation, SegmenterOptions, YuvImage};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

fn tiled(image: &YuvImage, width: usize, height: usize) -> YuvImage {
    let tile = |plane: &[u8]| -> Vec<u8> {
        (0..width * height)
            .map(|i| plane[(i / width % image.height()) * image.width() + i % width % image.width()])
            .collect()
    };
    YuvImage::from_planes(width, height, &tile(image.y_plane()), &tile(image.u_plane()), &tile(image.v_plane()))
        .unwrap()
}

fn low_level(criterion: &mut Criterion) {
    let Some(directory) = shared_data::aibo_data_dir("low_level benchmark") else { return };
    let (table, classes) = shared_data::general_table_and_classes(&directory);
    let segmenter = ColorSegmenter::new(table, classes, SegmenterOptions::default());
    let frames = shared_data::read_frames(&directory);
    let mut segmentation = Segmentation::new();

    let mut real = criterion.benchmark_group("low_level/real_frame");
    for (name, frame) in shared_data::FRAMES.iter().zip(&frames) {
        real.bench_function(*name, |bencher| bencher.iter(|| segmenter.segment(black_box(frame), &mut segmentation)));
    }
    // The four frames in turn, as a camera's stream: each frame then finds the branch predictors
    // trained on other frames, which costs a little more a frame than segmenting one frame again
    // and again as above (docs/low-level-speed.md has the figures). Throughput is per frame.
    real.throughput(Throughput::Elements(frames.len() as u64));
    real.bench_function("stream_of_four", |bencher| {
        bencher.iter(|| {
            for frame in &frames {
                segmenter.segment(black_box(frame), &mut segmentation);
            }
        })
    });
    real.finish();

    let mut sizes = criterion.benchmark_group("low_level/tiled_size");
    for (width, height) in [(176, 144), (320, 240), (640, 480)] {
        let frame = tiled(&frames[0], width, height);
        sizes.throughput(Throughput::Elements((width * height) as u64));
        sizes.bench_function(format!("{width}x{height}"), |bencher| {
            bencher.iter(|| segmenter.segment(black_box(&frame), &mut segmentation))
        });
    }
    sizes.finish();
}

criterion_group!(benches, low_level);
criterion_main!(benches);
