//! The pipeline against a naive reference: per-pixel classification and a 4-connected flood fill
//! give the same regions, field for field, on random images and random tables; and merging never
//! leaves a pair of same-colour regions that would still pass the density test; on every
//! instruction set this processor runs.

mod every_instruction_set;
mod flood_fill;

use cmpack_vision::{
    ColorClassSpec, ColorClasses, ColorSegmenter, InstructionSet, Region, Segmentation, SegmenterOptions, TableBits,
    ThresholdTable, YuvImage, passes_density_test,
};
use flood_fill::{NaiveRegion, as_naive, flood_fill, largest_first};
use proptest::prelude::*;

fn classes_with(count: usize, densities: &[f64], min_area: u32) -> ColorClasses {
    ColorClasses::new(
        (0..count)
            .map(|index| ColorClassSpec {
                name: format!("c{index}"),
                display_rgb: [0; 3],
                min_area,
                merge_density: densities[index % densities.len()],
            })
            .collect(),
    )
}

/// A random small table, a random image drawn mostly from a few pixel values (so that regions grow
/// large), and the number of classes.
fn scene() -> impl Strategy<Value = (ThresholdTable, YuvImage, usize)> {
    scene_of(1..48, 1..40)
}

/// As [`scene`], with rows of several 64-pixel mask words.
fn wide_scene() -> impl Strategy<Value = (ThresholdTable, YuvImage, usize)> {
    scene_of(65..330, 1..10)
}

fn scene_of(
    widths: std::ops::Range<usize>,
    heights: std::ops::Range<usize>,
) -> impl Strategy<Value = (ThresholdTable, YuvImage, usize)> {
    let bits = (1u8..=3, 1u8..=3, 1u8..=3);
    (bits, 2usize..6, widths, heights).prop_flat_map(|((y_bits, u_bits, v_bits), class_count, width, height)| {
        let bits = TableBits::new(y_bits, u_bits, v_bits).unwrap();
        let cells = proptest::collection::vec(0u8..(class_count as u8 + 2), bits.cell_count());
        let palette = proptest::collection::vec(any::<[u8; 3]>(), 1..5);
        let picks = proptest::collection::vec(0usize..64, width * height);
        (cells, palette, picks).prop_map(move |(cells, palette, picks)| {
            let mut table = ThresholdTable::new(bits);
            table.cells_mut().copy_from_slice(&cells);
            let pixel = |pick: usize, channel: usize| {
                palette.get(pick).map_or((pick * 37 + channel * 91) as u8, |value| value[channel])
            };
            let plane = |channel| picks.iter().map(|&pick| pixel(pick, channel)).collect::<Vec<u8>>();
            let image = YuvImage::from_planes(width, height, &plane(0), &plane(1), &plane(2)).unwrap();
            (table, image, class_count)
        })
    })
}

/// The segmenter's regions before merging, and their runs, against the flood fill of the same
/// classification, keeping regions of at least `min_area` pixels.
fn regions_match_a_flood_fill(
    table: &ThresholdTable,
    image: &YuvImage,
    class_count: usize,
    min_area: u32,
) -> Result<(), TestCaseError> {
    let segmenter = ColorSegmenter::new(
        table.clone(),
        classes_with(class_count, &[0.5], min_area),
        SegmenterOptions { merge_regions: false, ..SegmenterOptions::default() },
    );
    for (set, segmenter) in every_instruction_set::segmenters(&segmenter, "regions against a flood fill") {
        let mut segmentation = Segmentation::new();
        segmenter.segment(image, &mut segmentation);
        regions_of_segmentation_match_a_flood_fill(table, image, class_count, min_area, &segmentation)
            .map_err(|error| TestCaseError::fail(format!("{set}: {error}")))?;
    }
    Ok(())
}

/// [`regions_match_a_flood_fill`] for one segmentation.
fn regions_of_segmentation_match_a_flood_fill(
    table: &ThresholdTable,
    image: &YuvImage,
    class_count: usize,
    min_area: u32,
    segmentation: &Segmentation,
) -> Result<(), TestCaseError> {
    // Classes the colour file lacks are background, as in CMVision.
    let (width, height) = (image.width(), image.height());
    let classes: Vec<u8> = (0..width * height)
        .map(|i| {
            let class = table.class_of(image.y_plane()[i], image.u_plane()[i], image.v_plane()[i]);
            if (class as usize) < class_count { class } else { 0 }
        })
        .collect();
    prop_assert_eq!(segmentation.color_map(), &classes[..]);

    let (naive, labels) = flood_fill(&classes, width, height);
    for color in 1..class_count as u8 {
        let mut expected = largest_first(&naive, color);
        expected.retain(|(_, region)| region.area >= min_area);
        let found: Vec<NaiveRegion> = segmentation.regions_of(color).map(as_naive).collect();
        let expected_regions: Vec<NaiveRegion> = expected.iter().map(|(_, region)| region.clone()).collect();
        prop_assert_eq!(&found, &expected_regions);
        // Each region's chain of runs covers exactly its own pixels.
        for (region, (naive_id, _)) in segmentation.regions_of(color).zip(&expected) {
            let mut covered = 0;
            for run in segmentation.runs_of(region) {
                for x in run.x as usize..run.end() as usize {
                    prop_assert_eq!(labels[run.y as usize * width + x], *naive_id);
                }
                covered += run.width as u32;
            }
            prop_assert_eq!(covered, region.area);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn regions_before_merging_equal_a_flood_fill((table, image, class_count) in scene(), min_area in 0u32..4) {
        regions_match_a_flood_fill(&table, &image, class_count, min_area)?;
    }

    #[test]
    fn wide_rows_equal_a_flood_fill((table, image, class_count) in wide_scene(), min_area in 0u32..4) {
        regions_match_a_flood_fill(&table, &image, class_count, min_area)?;
    }

    #[test]
    fn merging_leaves_no_pair_that_passes_the_density_test(
        (table, image, class_count) in scene(),
        densities in proptest::collection::vec(0.05f64..1.0, 1..4),
    ) {
        let classes = classes_with(class_count, &densities, 0);
        let unmerged = ColorSegmenter::new(
            table.clone(),
            classes.clone(),
            SegmenterOptions { merge_regions: false, ..SegmenterOptions::default() },
        );
        let merged = ColorSegmenter::new(table, classes.clone(), SegmenterOptions::default())
            .with_instruction_set(InstructionSet::Portable)
            .unwrap();
        let (mut before, mut after) = (Segmentation::new(), Segmentation::new());
        unmerged.segment(&image, &mut before);
        merged.segment(&image, &mut after);
        // Every instruction set merges as the portable code does.
        for (set, merged_by_set) in every_instruction_set::segmenters(&merged, "merging") {
            let mut by_set = Segmentation::new();
            merged_by_set.segment(&image, &mut by_set);
            for color in 1..class_count as u8 {
                let found: Vec<&Region> = by_set.regions_of(color).collect();
                let expected: Vec<&Region> = after.regions_of(color).collect();
                prop_assert_eq!(found, expected, "{}, colour {}", set, color);
            }
        }
        for color in 1..class_count as u8 {
            let density = classes.get(color).unwrap().merge_density;
            let regions: Vec<&Region> = after.regions_of(color).collect();
            for (i, a) in regions.iter().enumerate() {
                for b in &regions[i + 1..] {
                    prop_assert!(!passes_density_test(a, b, density), "{a:?} and {b:?} still pass {density}");
                }
            }
            // Merging moves pixels between regions but never loses or invents any.
            let total = |segmentation: &Segmentation| segmentation.regions_of(color).map(|r| r.area).sum::<u32>();
            prop_assert_eq!(total(&before), total(&after));
            for pair in regions.windows(2) {
                prop_assert!(pair[0].area >= pair[1].area);
            }
            for region in &regions {
                let runs: Vec<_> = after.runs_of(region).collect();
                prop_assert_eq!(runs.iter().map(|run| run.width as u32).sum::<u32>(), region.area);
                let (sum_x, sum_y) = runs.iter().fold((0u64, 0u64), |(sx, sy), run| {
                    let w = run.width as u64;
                    (sx + w * run.x as u64 + w * (w - 1) / 2, sy + w * run.y as u64)
                });
                prop_assert_eq!((sum_x, sum_y), (region.sum_x, region.sum_y));
                prop_assert!(runs.iter().all(|run| run.x >= region.x1 && run.end() as u16 - 1 <= region.x2));
                prop_assert!(runs.iter().all(|run| run.y >= region.y1 && run.y <= region.y2));
            }
        }
    }
}
