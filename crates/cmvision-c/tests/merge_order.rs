//! The merge order on a small map where it matters: the largest region, offered the regions after
//! it in list order, absorbs the second, and then, grown, passes with the third, which lies beyond
//! where it could have reached before. The C offers every later region to the keeper as it is;
//! `cmpack-vision` filters the candidates by the keeper's reach, which must grow with the keeper:
//! filtered by the reach at the scan's start, it skipped the third, absorbed the fourth instead,
//! and could not take the third afterwards.

use cmpack_cmvision_c::{CmvisionC, RegionStats};
use cmpack_vision::{
    ColorClassSpec, ColorClasses, ColorSegmenter, Segmentation, SegmenterOptions, TableBits, ThresholdTable, YuvImage,
};

/// Class 1 where `x`, background where `.`; class 1 merges at density 0.5.
const MAP: [&str; 4] = ["...x.x..x", "..xx.x..x", "..x.xx..x", "...x....."];

/// The pixel value that the table classes as 1 (every other value is background).
const CLASS_ONE_PIXEL: u8 = 128;

fn segmenter(options: SegmenterOptions) -> ColorSegmenter {
    let mut table = ThresholdTable::new(TableBits::default());
    let cell = table.cell_index(CLASS_ONE_PIXEL, CLASS_ONE_PIXEL, CLASS_ONE_PIXEL);
    table.cells_mut()[cell] = 1;
    let class = |merge_density| ColorClassSpec { name: "c".into(), display_rgb: [0; 3], min_area: 1, merge_density };
    ColorSegmenter::new(table, ColorClasses::new(vec![class(1.0), class(0.5)]), options)
}

fn image() -> YuvImage {
    let plane: Vec<u8> =
        MAP.iter().flat_map(|row| row.bytes()).map(|cell| if cell == b'x' { CLASS_ONE_PIXEL } else { 0 }).collect();
    YuvImage::from_planes(MAP[0].len(), MAP.len(), &plane, &plane, &plane).unwrap()
}

fn stats(area: u32, (x1, y1): (u16, u16), (x2, y2): (u16, u16), (sum_x, sum_y): (u64, u64)) -> RegionStats {
    RegionStats { area, x1, y1, x2, y2, sum_x, sum_y }
}

/// Before merging: 4 pixels at the left (`a`), 4 beside it (`b`), 3 at the right edge (`c`) and
/// one below (`d`). `a` + `b` pass (8 of 12); then `a + b` + `c` pass (11 of 21, over 10.5), and
/// `d` no longer can (12 of 28).
fn expected_in_list_order() -> Vec<RegionStats> {
    vec![stats(11, (2, 0), (8, 2), (53, 12)), stats(1, (3, 3), (3, 3), (3, 3))]
}

#[test]
fn the_regions_before_merging_are_the_four_described() {
    let options = SegmenterOptions { merge_regions: false, ..SegmenterOptions::default() };
    let mut baseline = CmvisionC::new(&segmenter(options)).unwrap();
    baseline.segment(&image()).unwrap();
    let regions: Vec<RegionStats> = baseline.regions_of(1).map(RegionStats::from).collect();
    let expected = [
        stats(4, (2, 0), (3, 2), (10, 4)),
        stats(4, (4, 0), (5, 2), (19, 5)),
        stats(3, (8, 0), (8, 2), (24, 3)),
        stats(1, (3, 3), (3, 3), (3, 3)),
    ];
    assert_eq!(regions, expected);
}

#[test]
fn the_c_merges_in_list_order_with_the_keeper_as_it_has_grown() {
    let mut baseline = CmvisionC::new(&segmenter(SegmenterOptions::default())).unwrap();
    baseline.segment(&image()).unwrap();
    let regions: Vec<RegionStats> = baseline.regions_of(1).map(RegionStats::from).collect();
    assert_eq!(regions, expected_in_list_order());
    assert_eq!(baseline.region_count_of(1), 2);
    let merged = baseline.regions_of(1).next().unwrap();
    assert_eq!(baseline.runs_of(merged).map(|run| u32::from(run.width)).sum::<u32>(), 11);
}

/// The case this guards: filtered by the reach `a` (4 pixels, 2 x 3) had at the scan's start,
/// which ends at column 7, `c` (from column 8) would not be offered to `a + b`, which would absorb
/// `d` (9 of 16) instead and give [9 pixels (2,0)-(5,3), 3 pixels (8,0)-(8,2)].
#[test]
fn cmpack_merges_in_list_order_with_the_keeper_as_it_has_grown() {
    let mut segmentation = Segmentation::new();
    segmenter(SegmenterOptions::default()).segment(&image(), &mut segmentation);
    let regions: Vec<RegionStats> = segmentation.regions_of(1).map(RegionStats::from).collect();
    assert_eq!(regions, expected_in_list_order());
}
