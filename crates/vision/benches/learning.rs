//! Threshold learning from 200 labelled frames (the four real ERS-7 frames in turn, labelled by
//! `7general.tm`): accumulating the pixels and spreading and deciding the 4, 6, 6-bit table.

#[path = "../tests/shared_data/mod.rs"]
mod shared_data;

use std::hint::black_box;

use cmpack_vision::{
    ColorSegmenter, DEFAULT_FALLOFF, Segmentation, SegmenterOptions, TableBits, ThresholdLearner, UvOrder,
};
use criterion::{Criterion, criterion_group, criterion_main};

fn learning(criterion: &mut Criterion) {
    let Some(directory) = shared_data::aibo_data_dir("learning benchmark") else { return };
    let (table, classes) = shared_data::general_table_and_classes(&directory);
    let teacher = ColorSegmenter::new(table, classes.clone(), SegmenterOptions::default());
    let mut segmentation = Segmentation::new();
    let labelled: Vec<_> = shared_data::read_frames(&directory)
        .into_iter()
        .map(|frame| {
            teacher.segment(&frame, &mut segmentation);
            (frame, segmentation.color_map().to_vec())
        })
        .collect();
    let mut group = criterion.benchmark_group("learning");
    group.sample_size(10);
    group.bench_function("200_frames_4_6_6", |bencher| {
        bencher.iter(|| {
            let mut learner = ThresholdLearner::new(TableBits::default(), classes.len(), UvOrder::Uv).unwrap();
            for (frame, labels) in labelled.iter().cycle().take(200) {
                learner.add_image(frame, labels).unwrap();
            }
            black_box(learner.learn(DEFAULT_FALLOFF, &[]).unwrap())
        })
    });
    group.finish();
}

criterion_group!(benches, learning);
criterion_main!(benches);
