//! The four real ERS-7 frames with `7general.tm` + `default.col`: the C baseline and
//! `cmpack-vision` give the same runs and the same regions of every colour, in the same order,
//! with merging and without, and with merging at lower densities than the file's, where it
//! absorbs far more regions; on every instruction set this processor runs.

#[path = "../../vision/tests/every_instruction_set/mod.rs"]
mod every_instruction_set;
#[path = "../../vision/tests/shared_data/mod.rs"]
mod shared_data;

mod agreement;

use agreement::{Outcome, compare};
use cmpack_cmvision_c::CmvisionC;
use cmpack_vision::{ColorClassSpec, ColorClasses, ColorSegmenter, Segmentation, SegmenterOptions};

/// Each frame's outcome with the given options and, if given, every class's merge density
/// replaced; `None` when the real files are absent.
fn outcomes_on_real_frames(test_name: &str, merge: bool, density: Option<f64>) -> Option<Vec<Outcome>> {
    let directory = shared_data::aibo_data_dir(test_name)?;
    let (table, mut classes) = shared_data::general_table_and_classes(&directory);
    if let Some(merge_density) = density {
        classes =
            ColorClasses::new(classes.iter().map(|class| ColorClassSpec { merge_density, ..class.clone() }).collect());
    }
    let options = SegmenterOptions { merge_regions: merge, ..SegmenterOptions::default() };
    let segmenter = ColorSegmenter::new(table, classes, options);
    let mut baseline = CmvisionC::new(&segmenter).unwrap();
    let mut segmentation = Segmentation::new();
    let frames = shared_data::read_frames(&directory);
    let mut outcomes_of_every_set = Vec::new();
    // Every instruction set agrees with the C; the outcomes are each set's, all alike.
    for (set, segmenter) in every_instruction_set::segmenters(&segmenter, test_name) {
        let outcomes: Vec<Outcome> = shared_data::FRAMES
            .iter()
            .zip(&frames)
            .map(|(name, frame)| {
                let outcome = compare(&segmenter, &mut baseline, frame, &mut segmentation);
                outcome.unwrap_or_else(|difference| panic!("{set}, {name}: {difference}"))
            })
            .collect();
        outcomes_of_every_set = outcomes;
    }
    Some(outcomes_of_every_set)
}

/// Regions absorbed by merging, over the four frames.
fn absorbed(merged: &[Outcome], unmerged: &[Outcome]) -> usize {
    merged.iter().zip(unmerged).map(|(merged, unmerged)| unmerged.regions - merged.regions).sum()
}

#[test]
fn unmerged_regions_agree_on_every_real_frame() {
    let Some(outcomes) = outcomes_on_real_frames("unmerged regions on real frames", false, None) else { return };
    for (frame, outcome) in shared_data::FRAMES.iter().zip(&outcomes) {
        // Real work was compared, and minimum areas dropped some regions.
        assert!(outcome.regions > 90 && outcome.regions < outcome.regions_found, "{frame}: {outcome:?}");
    }
}

#[test]
fn merged_regions_agree_on_every_real_frame() {
    let Some(merged) = outcomes_on_real_frames("merged regions on real frames", true, None) else { return };
    let unmerged = outcomes_on_real_frames("merged regions on real frames", false, None).unwrap();
    // The file's densities (0.75) merge rarely on these frames, but they do.
    assert!(absorbed(&merged, &unmerged) > 0, "{merged:?} merged, {unmerged:?} not");
}

#[test]
fn regions_merged_at_lower_densities_agree_on_every_real_frame() {
    for density in [0.2, 0.4] {
        let name = "regions merged at lower densities on real frames";
        let Some(merged) = outcomes_on_real_frames(name, true, Some(density)) else { return };
        let unmerged = outcomes_on_real_frames(name, false, Some(density)).unwrap();
        let absorbed = absorbed(&merged, &unmerged);
        assert!(absorbed > 100, "density {density}: {merged:?} merged, {unmerged:?} not");
    }
}
