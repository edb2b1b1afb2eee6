//! Frames of any size: the AIBO's 176x144, a single pixel, odd widths, and full HD, each with known
//! regions; one `Segmentation` reused across sizes; on every instruction set this processor runs.

mod every_instruction_set;

use cmpack_vision::{
    ColorClassSpec, ColorClasses, ColorSegmenter, InstructionSet, Segmentation, SegmenterOptions, TableBits,
    ThresholdTable, YuvImage,
};

/// Y = 200 is class 1; everything else background.
fn segmenter() -> ColorSegmenter {
    let mut table = ThresholdTable::new(TableBits::default());
    for u in 0..=255u8 {
        for v in 0..=255u8 {
            let cell = table.cell_index(200, u, v);
            table.cells_mut()[cell] = 1;
        }
    }
    let class = |name: &str| ColorClassSpec { name: name.into(), display_rgb: [0; 3], min_area: 1, merge_density: 0.9 };
    ColorSegmenter::new(
        table,
        ColorClasses::new(vec![class("background"), class("target")]),
        SegmenterOptions::default(),
    )
}

/// An inclusive pixel box `(x1, y1, x2, y2)`.
type PixelBox = (usize, usize, usize, usize);

/// A frame with class-1 rectangles `(x1, y1, x2, y2)` (inclusive) on background.
fn frame(width: usize, height: usize, boxes: &[PixelBox]) -> YuvImage {
    let mut y_plane = vec![16u8; width * height];
    for &(x1, y1, x2, y2) in boxes {
        for row in y1..=y2 {
            y_plane[row * width + x1..=row * width + x2].fill(200);
        }
    }
    YuvImage::from_planes(width, height, &y_plane, &vec![128; width * height], &vec![128; width * height]).unwrap()
}

#[test]
fn every_size_finds_its_rectangles() {
    for (set, segmenter) in every_instruction_set::segmenters(&segmenter(), "frame sizes") {
        finds_rectangles_of_every_size(set, &segmenter);
    }
}

/// The cases of [`every_size_finds_its_rectangles`] by one segmenter, of instruction set `set`.
fn finds_rectangles_of_every_size(set: InstructionSet, segmenter: &ColorSegmenter) {
    let mut segmentation = Segmentation::new();
    let cases: [(usize, usize, Vec<PixelBox>); 5] = [
        (176, 144, vec![(10, 20, 30, 40), (100, 100, 175, 143)]),
        (1, 1, vec![(0, 0, 0, 0)]),
        (13, 3, vec![(12, 0, 12, 2), (0, 1, 3, 1)]),
        (1920, 1080, vec![(0, 0, 1919, 0), (900, 500, 1500, 1079)]),
        (640, 480, vec![]),
    ];
    for (width, height, boxes) in cases {
        segmenter.segment(&frame(width, height, &boxes), &mut segmentation);
        let mut found: Vec<(usize, usize, usize, usize, u32)> = segmentation
            .regions_of(1)
            .map(|r| (r.x1 as usize, r.y1 as usize, r.x2 as usize, r.y2 as usize, r.area))
            .collect();
        found.sort();
        let mut expected: Vec<_> =
            boxes.iter().map(|&(x1, y1, x2, y2)| (x1, y1, x2, y2, ((x2 - x1 + 1) * (y2 - y1 + 1)) as u32)).collect();
        expected.sort();
        assert_eq!(found, expected, "{set}, {width}x{height}");
        assert_eq!(segmentation.color_map().len(), width * height);
        assert!(segmentation.runs().len() >= height, "every row has a run");
    }
}
