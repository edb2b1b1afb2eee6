//! Helpers for the detectors' tests: small colour maps drawn as text, segmented, and cameras to look through them.

use cmpack_aibo::{BodyPosture, CameraModel, HeadAngles, HeadGeometry};
use cmpack_field::FieldColor;

use crate::low_level::color_classes::{ColorClassSpec, ColorClasses};
use crate::low_level::segmenter::{ColorSegmenter, Segmentation, SegmenterOptions};
use crate::low_level::threshold_table::{TableBits, ThresholdTable};

/// The class a character stands for: `.` background, `o` orange, `p` pink, `y` yellow, `c` cyan,
/// `g` green, `w` white, `r` red, `b` blue.
fn class_of(character: char) -> FieldColor {
    match character {
        'o' => FieldColor::Orange,
        'p' => FieldColor::Pink,
        'y' => FieldColor::Yellow,
        'c' => FieldColor::Cyan,
        'g' => FieldColor::Green,
        'w' => FieldColor::White,
        'r' => FieldColor::Red,
        'b' => FieldColor::Blue,
        _ => FieldColor::Background,
    }
}

/// The field's colour classes, every region kept (minimum area 1), no merging.
fn segmenter() -> ColorSegmenter {
    let classes = FieldColor::ALL
        .iter()
        .map(|class| ColorClassSpec {
            name: class.name().to_owned(),
            display_rgb: [0; 3],
            min_area: 1,
            merge_density: 1.0,
        })
        .collect();
    let options = SegmenterOptions { merge_regions: false, ..SegmenterOptions::default() };
    ColorSegmenter::new(ThresholdTable::new(TableBits::default()), ColorClasses::new(classes), options)
}

/// Segments the colour map drawn by `rows` (one string per image row, all the same length).
pub fn segmentation_of(rows: &[&str]) -> Segmentation {
    let width = rows.first().map_or(0, |row| row.chars().count());
    let color_map: Vec<u8> = rows.iter().flat_map(|row| row.chars().map(|c| class_of(c).index())).collect();
    let mut segmentation = Segmentation::new();
    segmenter().segment_color_map(&color_map, width, rows.len(), &mut segmentation);
    segmentation
}

/// Whether pixel (x, y) is inside a drawn shape.
pub type PixelTest<'a> = dyn Fn(usize, usize) -> bool + 'a;

/// Draws `class` into a `width` x `height` colour map over `background` wherever `inside(x, y)` holds, and segments it.
pub fn segmentation_drawn(
    width: usize,
    height: usize,
    background: FieldColor,
    shapes: &[(FieldColor, &PixelTest)],
) -> Segmentation {
    let mut color_map = vec![background.index(); width * height];
    for (class, inside) in shapes {
        for y in 0..height {
            for x in 0..width {
                if inside(x, y) {
                    color_map[y * width + x] = class.index();
                }
            }
        }
    }
    let mut segmentation = Segmentation::new();
    segmenter().segment_color_map(&color_map, width, height, &mut segmentation);
    segmentation
}

/// The default stance's camera with head `tilt`, `pan`, `roll`, seeing the full 176x144 frame.
pub fn full_frame_camera(tilt: f64, pan: f64, roll: f64) -> CameraModel {
    let head = HeadGeometry::default();
    CameraModel::new(&head, &BodyPosture::default(), &HeadAngles::new(tilt, pan, roll, &head).unwrap())
}
