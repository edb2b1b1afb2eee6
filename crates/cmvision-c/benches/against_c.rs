//! The whole low-level pipeline (table lookup to merged, sorted regions) per frame, by the C
//! baseline and by `cmpack-vision`, side by side on each of the four real ERS-7 frames with
//! `7general.tm` + `default.col`.

#[path = "../../vision/tests/shared_data/mod.rs"]
mod shared_data;

use std::hint::black_box;

use cmpack_cmvision_c::CmvisionC;
use cmpack_vision::{ColorSegmenter, Segmentation, SegmenterOptions};
use criterion::{Criterion, criterion_group, criterion_main};

fn against_c(criterion: &mut Criterion) {
    let Some(directory) = shared_data::aibo_data_dir("against_c benchmark") else { return };
    let (table, classes) = shared_data::general_table_and_classes(&directory);
    let segmenter = ColorSegmenter::new(table, classes, SegmenterOptions::default());
    let mut baseline = CmvisionC::new(&segmenter).unwrap();
    let frames = shared_data::read_frames(&directory);
    let mut segmentation = Segmentation::new();

    let mut group = criterion.benchmark_group("cmvision_c/real_frame");
    for (name, frame) in shared_data::FRAMES.iter().zip(&frames) {
        group.bench_function(format!("{name}/c"), |bencher| {
            bencher.iter(|| baseline.segment(black_box(frame)).unwrap())
        });
        group.bench_function(format!("{name}/cmpack"), |bencher| {
            bencher.iter(|| segmenter.segment(black_box(frame), &mut segmentation))
        });
    }
    group.finish();
}

criterion_group!(benches, against_c);
criterion_main!(benches);
