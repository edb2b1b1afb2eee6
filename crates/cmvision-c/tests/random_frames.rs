//! Random small frames, tables and colour classes: the C baseline and `cmpack-vision` give the
//! same runs and the same regions of every colour, in the same order, with merging and without;
//! on every instruction set this processor runs.

mod agreement;
#[path = "../../vision/tests/every_instruction_set/mod.rs"]
mod every_instruction_set;

use std::cell::{Cell, RefCell};

use agreement::compare;
use cmpack_cmvision_c::CmvisionC;
use cmpack_vision::{
    ColorClassSpec, ColorClasses, ColorSegmenter, InstructionSet, Segmentation, SegmenterOptions, TableBits,
    ThresholdTable, YuvImage,
};
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

/// A frame drawn mostly from a few pixel values (so that regions grow and touch), a table of 64
/// coarse cells (two high bits of each channel) naming a few classes and some classes beyond
/// them, and each class's minimum area and merge density.
#[derive(Debug, Clone)]
struct Scene {
    width: usize,
    height: usize,
    coarse_cells: Vec<u8>,
    palette: Vec<[u8; 3]>,
    /// Each pixel's palette entry; picks past the palette are fixed values of their own.
    picks: Vec<usize>,
    min_areas: Vec<u32>,
    densities: Vec<f64>,
}

fn scene() -> impl Strategy<Value = Scene> {
    (2usize..6, 1usize..40, 1usize..30).prop_flat_map(|(class_count, width, height)| {
        (
            vec(0u8..class_count as u8 + 2, 64),
            vec(any::<[u8; 3]>(), 1..5),
            vec(0usize..8, width * height),
            vec(1u32..5, class_count),
            vec(prop_oneof![0.0f64..1.0, Just(0.5), Just(0.0)], class_count),
        )
            .prop_map(move |(coarse_cells, palette, picks, min_areas, densities)| Scene {
                width,
                height,
                coarse_cells,
                palette,
                picks,
                min_areas,
                densities,
            })
    })
}

impl Scene {
    fn segmenter(&self, options: SegmenterOptions) -> ColorSegmenter {
        let mut table = ThresholdTable::new(TableBits::default());
        for (index, cell) in table.cells_mut().iter_mut().enumerate() {
            let (y, u, v) = (index >> 12, (index >> 6) & 63, index & 63);
            *cell = self.coarse_cells[(y >> 2) << 4 | (u >> 4) << 2 | (v >> 4)];
        }
        let classes = self
            .min_areas
            .iter()
            .zip(&self.densities)
            .enumerate()
            .map(|(index, (&min_area, &merge_density))| ColorClassSpec {
                name: format!("c{index}"),
                display_rgb: [0; 3],
                min_area,
                merge_density,
            })
            .collect();
        ColorSegmenter::new(table, ColorClasses::new(classes), options)
    }

    fn image(&self) -> YuvImage {
        let pixel = |pick: usize, channel: usize| {
            self.palette.get(pick).map_or((pick * 37 + channel * 91) as u8, |value| value[channel])
        };
        let plane = |channel| self.picks.iter().map(|&pick| pixel(pick, channel)).collect::<Vec<u8>>();
        YuvImage::from_planes(self.width, self.height, &plane(0), &plane(1), &plane(2)).unwrap()
    }
}

/// `image` repeated twice across and twice down, with its rows shifted a pixel.
fn tiled_twice(image: &YuvImage) -> YuvImage {
    let (width, height) = (2 * image.width(), 2 * image.height());
    let tile = |plane: &[u8]| -> Vec<u8> {
        (0..width * height)
            .map(|i| plane[(i / width % image.height()) * image.width() + (i % width + 1) % image.width()])
            .collect()
    };
    YuvImage::from_planes(width, height, &tile(image.y_plane()), &tile(image.u_plane()), &tile(image.v_plane()))
        .unwrap()
}

/// How a run of scenes went.
#[derive(Debug, Clone, Copy, Default)]
struct Tally {
    /// Scenes with regions listed.
    with_regions: usize,
    /// Scenes where merging absorbed regions.
    with_merges: usize,
}

/// Runs `cases` random scenes through both, with merging on or off, and fails at the first
/// difference.
fn agree_on_random_scenes(merge: bool, cases: u32) -> Tally {
    let options = SegmenterOptions { merge_regions: merge, ..SegmenterOptions::default() };
    let tally = Cell::new(Tally::default());
    let mut runner = TestRunner::new(Config { cases, failure_persistence: None, ..Config::default() });
    // Reused from scene to scene, as from frame to frame.
    let segmentation = RefCell::new(Segmentation::new());
    let result = runner.run(&scene(), |scene| {
        let segmentation = &mut segmentation.borrow_mut();
        let segmenter = scene.segmenter(options);
        let mut baseline = CmvisionC::new(&segmenter).unwrap();
        let image = scene.image();
        let mut counts = tally.get();
        // A larger frame first, so that the C's buffers hold more than the scene's frame.
        for (set, segmenter) in every_instruction_set::segmenters(&segmenter, "random scenes") {
            for frame in [tiled_twice(&image), image.clone()] {
                let outcome = compare(&segmenter, &mut baseline, &frame, segmentation)
                    .map_err(|difference| TestCaseError::fail(format!("{set}: {difference}")))?;
                if set != InstructionSet::Portable {
                    continue;
                }
                counts.with_regions += usize::from(outcome.regions > 0);
                if merge {
                    let unmerged = unmerged_region_count(&scene, &frame);
                    counts.with_merges += usize::from(unmerged > outcome.regions);
                }
            }
        }
        tally.set(counts);
        Ok(())
    });
    if let Err(error) = result {
        panic!("{error}");
    }
    tally.get()
}

/// Regions listed without merging, over all colours (by `cmpack-vision`).
fn unmerged_region_count(scene: &Scene, frame: &YuvImage) -> usize {
    let mut unmerged = Segmentation::new();
    scene
        .segmenter(SegmenterOptions { merge_regions: false, ..SegmenterOptions::default() })
        .segment(frame, &mut unmerged);
    (1..scene.min_areas.len() as u8).map(|color| unmerged.region_ids_of(color).len()).sum()
}

#[test]
fn unmerged_regions_agree_on_random_scenes() {
    let tally = agree_on_random_scenes(false, 600);
    assert!(tally.with_regions > 600, "{tally:?} over 600 scenes of two frames");
}

#[test]
fn merged_regions_agree_on_random_scenes() {
    let tally = agree_on_random_scenes(true, 600);
    assert!(tally.with_regions > 600, "{tally:?} over 600 scenes of two frames");
    assert!(tally.with_merges > 300, "{tally:?} over 600 scenes of two frames");
}
