//! Every instruction set against the portable code, one test a set, on noisy frames of many sizes
//! and on the real frames: the same colour map, runs and regions. A set this processor lacks is
//! reported as skipped in the test output (not a failure, in CI or not), and forcing it is an error.

mod every_instruction_set;
mod shared_data;

use cmpack_vision::{
    ColorClassSpec, ColorClasses, ColorSegmenter, InstructionSet, InstructionSetError, Region, Segmentation,
    SegmenterOptions, TableBits, ThresholdTable, YuvImage,
};

/// A table of CMVision's bits whose cells hold classes 0 to 4 at random, with classes that keep
/// regions of 2 pixels or more and merge at density 0.5.
fn noise_segmenter() -> ColorSegmenter {
    let mut table = ThresholdTable::new(TableBits::default());
    for (cell, class) in table.cells_mut().iter_mut().enumerate() {
        *class = ((cell as u32).wrapping_mul(0x9e37_79b9) >> 29) as u8 % 5;
    }
    let class = |index: usize| ColorClassSpec {
        name: format!("c{index}"),
        display_rgb: [0; 3],
        min_area: 2,
        merge_density: 0.5,
    };
    ColorSegmenter::new(table, ColorClasses::new((0..5).map(class).collect()), SegmenterOptions::default())
}

/// A frame whose colours drift across the table with noise, so that neighbours often share a class.
fn noisy_frame(width: usize, height: usize, seed: u32) -> YuvImage {
    let mut state = seed;
    let mut noise = || {
        state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (state >> 28) as usize
    };
    let mut planes = [(); 3].map(|_| Vec::with_capacity(width * height));
    for row in 0..height {
        for column in 0..width {
            planes[0].push((40 + (column / 3 + 2 * row) % 160 + noise()) as u8);
            planes[1].push((100 + (column / 9 + row / 7) % 48 + noise()) as u8);
            planes[2].push((96 + (column / 13 + row / 5) % 56 + noise()) as u8);
        }
    }
    let [y, u, v] = planes;
    YuvImage::from_planes(width, height, &y, &u, &v).unwrap()
}

/// Everything a segmentation gives: the colour map, the runs and each colour's regions.
fn outcome(segmenter: &ColorSegmenter, frame: &YuvImage) -> (Vec<u8>, Vec<cmpack_vision::Run>, Vec<Vec<Region>>) {
    let mut segmentation = Segmentation::new();
    segmenter.segment(frame, &mut segmentation);
    let regions =
        (0..segmenter.classes().len() as u8).map(|color| segmentation.regions_of(color).copied().collect()).collect();
    (segmentation.color_map().to_vec(), segmentation.runs().to_vec(), regions)
}

/// Segments noisy frames of many sizes (the AIBO's, rows narrower than a vector step, rows wider
/// than the vector loop takes) and the real frames with `set` and with the portable code, and
/// checks that they agree; reports the set as skipped where this processor lacks it.
fn path_matches_portable(set: InstructionSet, test_name: &str) {
    if let Err(error) = set.check() {
        every_instruction_set::report_skipped(test_name, set, &error.to_string());
        return;
    }
    let mut cases: Vec<(String, ColorSegmenter, YuvImage)> = Vec::new();
    for (width, height) in [(176, 144), (208, 160), (63, 5), (64, 3), (1, 1), (255, 4), (256, 4), (961, 6), (1920, 4)] {
        cases.push((format!("noise {width}x{height}"), noise_segmenter(), noisy_frame(width, height, width as u32)));
    }
    if let Some(directory) = shared_data::aibo_data_dir(test_name) {
        let (table, classes) = shared_data::general_table_and_classes(&directory);
        let segmenter = ColorSegmenter::new(table, classes, SegmenterOptions::default());
        for (name, frame) in shared_data::FRAMES.iter().zip(shared_data::read_frames(&directory)) {
            cases.push((name.to_string(), segmenter.clone(), frame));
        }
    }
    for (name, segmenter, frame) in cases {
        let portable = segmenter.clone().with_instruction_set(InstructionSet::Portable).unwrap();
        let by_set = segmenter.with_instruction_set(set).unwrap();
        assert_eq!(by_set.instruction_set(), set);
        let expected = outcome(&portable, &frame);
        let has_regions = expected.2.iter().skip(1).any(|regions| !regions.is_empty());
        assert!(has_regions || frame.width() * frame.height() < 64, "{name}: no regions at all");
        assert!(outcome(&by_set, &frame) == expected, "{set} differs from the portable code on {name}");
    }
}

#[test]
fn portable_path_runs_everywhere() {
    path_matches_portable(InstructionSet::Portable, "portable_path_runs_everywhere");
}

#[test]
fn avx2_path_matches_portable() {
    path_matches_portable(InstructionSet::Avx2, "avx2_path_matches_portable");
}

#[test]
fn avx512_path_matches_portable() {
    path_matches_portable(InstructionSet::Avx512, "avx512_path_matches_portable");
}

#[test]
fn forcing_a_set_this_processor_lacks_is_an_error_and_names_the_set() {
    for set in InstructionSet::ALL {
        match noise_segmenter().with_instruction_set(set) {
            Ok(segmenter) => assert_eq!(segmenter.instruction_set(), set),
            Err(error) => {
                assert!(matches!(error, InstructionSetError::Unavailable { set: missing, .. } if missing == set));
                assert!(error.to_string().contains(set.name()), "{error}");
            }
        }
    }
    assert!(InstructionSet::Portable.check().is_ok());
    assert!(InstructionSet::best_available().check().is_ok());
}
