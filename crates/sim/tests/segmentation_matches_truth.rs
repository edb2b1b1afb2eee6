//! Segmenting rendered frames with the shipped table (`config/vision/rendered.tm` and `.col`) finds
//! the ball, every visible marker band and the goal as regions whose boxes match the truth: within
//! 1 pixel in clean frames, within 2 pixels with noise, vignetting and shading on.

mod common;

use std::path::PathBuf;

use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::render::{CameraEffects, ObjectKind, Scene, ViewTruth};
use cmpack_vision::{ColorClasses, ColorSegmenter, Region, Segmentation, SegmenterOptions, ThresholdTable};

/// Objects smaller than this in the truth are not asked for (the segmenter drops tiny regions).
const SMALLEST_CHECKED_OBJECT: u32 = 12;

fn shipped_segmenter() -> ColorSegmenter {
    let directory = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../config/vision");
    let table = ThresholdTable::read_tm(&directory.join("rendered.tm")).unwrap();
    let classes = ColorClasses::read_col(&directory.join("rendered.col")).unwrap();
    ColorSegmenter::new(table, classes, SegmenterOptions::default())
}

fn views() -> Vec<(&'static str, Scene)> {
    let field = Field::default;
    vec![
        (
            "near the ball",
            common::scene(
                field(),
                Isometry2::new(1.0, -0.15, 0.17),
                [-0.26, 0.0, 0.0],
                Some(Point2::new(1.4, -0.08)),
                vec![],
            ),
        ),
        (
            "facing a halfway marker",
            common::scene(field(), Isometry2::new(0.1, -0.2, 1.48), [0.09, 0.0, 0.0], None, vec![]),
        ),
        (
            "towards the yellow goal",
            common::scene(
                field(),
                Isometry2::new(0.6, 0.3, -0.1),
                [0.0, 0.0, 0.0],
                Some(Point2::new(0.9, -0.5)),
                vec![],
            ),
        ),
        (
            "from the goal",
            common::scene(
                field(),
                Isometry2::new(-1.95, 0.1, 0.0),
                [0.0, 0.0, 0.0],
                Some(Point2::new(-1.2, -0.2)),
                vec![],
            ),
        ),
        (
            "towards the sky-blue goal",
            common::scene(field(), Isometry2::new(-0.9, -0.3, 3.05), [0.05, -0.2, 0.0], None, vec![]),
        ),
        ("into a corner", common::scene(field(), Isometry2::new(-0.6, -0.7, -2.4), [0.1, 0.0, 0.0], None, vec![])),
    ]
}

/// The largest difference between the box edges of the best-overlapping region of `class`, or `None`
/// when no region of that class overlaps the box.
fn box_error(segmentation: &Segmentation, class: u8, truth_box: [u32; 4]) -> Option<(u32, Region)> {
    let [x0, y0, x1, y1] = truth_box;
    let overlap = |region: &Region| {
        let width = (x1.min(u32::from(region.x2)) + 1).saturating_sub(x0.max(u32::from(region.x1)));
        let height = (y1.min(u32::from(region.y2)) + 1).saturating_sub(y0.max(u32::from(region.y1)));
        width * height
    };
    let region =
        segmentation.regions_of(class).filter(|region| overlap(region) > 0).max_by_key(|region| overlap(region))?;
    let edges = [(region.x1, x0), (region.y1, y0), (region.x2, x1), (region.y2, y1)];
    Some((edges.iter().map(|(found, truth)| u32::from(*found).abs_diff(*truth)).max().unwrap_or(0), *region))
}

fn check(effects: CameraEffects, tolerance: u32) -> usize {
    let segmenter = shipped_segmenter();
    let mut segmentation = Segmentation::new();
    let mut checked = 0;
    let mut failures = Vec::new();
    for (seed, (name, scene)) in views().into_iter().enumerate() {
        let view = common::render(&scene, effects, seed as u64);
        let truth = ViewTruth::new(&view, &scene);
        segmenter.segment(&view.frame.to_yuv_image().unwrap(), &mut segmentation);
        let wanted = truth.objects.iter().filter(|object| {
            matches!(object.kind, ObjectKind::Ball | ObjectKind::MarkerBand { .. } | ObjectKind::Goal { .. })
                && object.pixel_count >= SMALLEST_CHECKED_OBJECT
        });
        for object in wanted {
            match box_error(&segmentation, object.class.index(), object.pixel_box) {
                Some((error, _)) if error <= tolerance => checked += 1,
                Some((error, region)) => failures.push(format!(
                    "{name}: {} truth box {:?}, region [{}, {}, {}, {}] off by {error}",
                    object.name, object.pixel_box, region.x1, region.y1, region.x2, region.y2
                )),
                None => failures.push(format!("{name}: {} ({} pixels) has no region", object.name, object.pixel_count)),
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    checked
}

#[test]
fn clean_frames_segment_to_the_truth_boxes_within_a_pixel() {
    let checked = check(CameraEffects::clean(), 1);
    assert!(checked >= 14, "only {checked} objects checked");
}

#[test]
fn noisy_frames_segment_to_the_truth_boxes_within_two_pixels() {
    let checked = check(CameraEffects::default(), 2);
    assert!(checked >= 14, "only {checked} objects checked");
}
