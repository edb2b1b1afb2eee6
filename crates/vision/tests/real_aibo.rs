//! The real AIBO files of `../shared/data/aibo`: every threshold map and colour file loads, both cell
//! orders agree with their raw bytes, and segmenting the real frames with `7general.tm` + `default.col`
//! gives pinned region lists; a table learned from labels that a real table made agrees with it on a
//! frame it did not learn from.

mod every_instruction_set;
mod flood_fill;
mod shared_data;

use std::fmt::Write;
use std::path::Path;

use cmpack_vision::{
    ColorClasses, ColorSegmenter, DEFAULT_FALLOFF, InstructionSet, Segmentation, SegmenterOptions, TableBits,
    ThresholdLearner, ThresholdTable, UvOrder,
};

#[test]
fn all_three_threshold_maps_load_in_their_own_cell_orders() {
    let Some(directory) = shared_data::aibo_data_dir("threshold maps") else { return };
    // (file, header length, u fastest?)
    for (name, header_length, u_fastest) in
        [("7general.tm", 20, false), ("210genrl.tm", 19, true), ("ttt.tm", 19, true)]
    {
        let path = directory.join(name);
        let table = ThresholdTable::read_tm(&path).unwrap();
        assert_eq!(table.bits(), TableBits::default(), "{name}");
        let raw = std::fs::read(&path).unwrap();
        let body = &raw[header_length..header_length + 65536];
        for (y, u, v) in [(0usize, 0usize, 0usize), (5, 17, 40), (9, 33, 2), (15, 63, 63), (12, 40, 21), (3, 60, 1)] {
            let raw_index = if u_fastest { (y << 12) | (v << 6) | u } else { (y << 12) | (u << 6) | v };
            let class = table.class_of((y << 4) as u8, (u << 2) as u8, (v << 2) as u8);
            assert_eq!(class, body[raw_index], "{name} cell ({y}, {u}, {v})");
        }
        let mut counts = [0usize; 256];
        for &cell in table.cells() {
            counts[cell as usize] += 1;
        }
        let mut raw_counts = [0usize; 256];
        for &cell in body {
            raw_counts[cell as usize] += 1;
        }
        assert_eq!(counts, raw_counts, "{name}: a transposition keeps every cell");
    }
}

#[test]
fn both_colour_files_load() {
    let Some(directory) = shared_data::aibo_data_dir("colour files") else { return };
    let default = ColorClasses::read_col(&directory.join("default.col")).unwrap();
    let names: Vec<&str> = default.iter().map(|class| class.name.as_str()).collect();
    assert_eq!(names, ["unclassified", "unsaturated", "green", "yellow", "orange", "pink", "blue"]);
    assert_eq!(default.get(4).unwrap().display_rgb, [235, 127, 52]);
    assert_eq!((default.get(4).unwrap().min_area, default.get(4).unwrap().merge_density), (8, 0.75));
    let ttt = ColorClasses::read_col(&directory.join("ttt.col")).unwrap();
    assert_eq!(ttt.len(), 10);
    assert_eq!(ttt.index_of("magenta"), Some(8));
}

/// A compact, readable account of a segmentation: run count, then per colour the region count and
/// the three largest regions as `area@(x1,y1)-(x2,y2)c(cx,cy)`.
fn digest(segmenter: &ColorSegmenter, segmentation: &Segmentation) -> String {
    let mut text = format!("runs {}", segmentation.runs().len());
    for (index, class) in segmenter.classes().iter().enumerate().skip(1) {
        let regions: Vec<_> = segmentation.regions_of(index as u8).collect();
        write!(text, "; {} {}", class.name, regions.len()).unwrap();
        for region in regions.iter().take(3) {
            let (cx, cy) = region.centroid();
            write!(
                text,
                " {}@({},{})-({},{})c({cx:.1},{cy:.1})",
                region.area, region.x1, region.y1, region.x2, region.y2
            )
            .unwrap();
        }
    }
    text
}

/// Each real frame's digest, by each instruction set this processor runs.
fn segment_real_frames(directory: &Path, options: SegmenterOptions) -> Vec<(InstructionSet, Vec<String>)> {
    let (table, classes) = shared_data::general_table_and_classes(directory);
    let segmenter = ColorSegmenter::new(table, classes, options);
    let frames = shared_data::read_frames(directory);
    let mut segmentation = Segmentation::new();
    every_instruction_set::segmenters(&segmenter, "real frames")
        .into_iter()
        .map(|(set, segmenter)| {
            let digests = frames
                .iter()
                .map(|image| {
                    assert_eq!((image.width(), image.height()), (208, 160));
                    segmenter.segment(image, &mut segmentation);
                    digest(&segmenter, &segmentation)
                })
                .collect();
            (set, digests)
        })
        .collect()
}

#[test]
fn real_frames_segment_to_pinned_regions() {
    let Some(directory) = shared_data::aibo_data_dir("real frames") else { return };
    for (set, found) in segment_real_frames(&directory, SegmenterOptions::default()) {
        if std::env::var("PRINT_DIGESTS").is_ok() {
            for line in &found {
                println!("{set}: {line}");
            }
        }
        assert_eq!(found, PINNED_MERGED, "{set}");
    }
}

#[test]
fn real_frames_before_merging_equal_a_flood_fill() {
    let Some(directory) = shared_data::aibo_data_dir("real frames, flood fill") else { return };
    let (table, mut classes) = shared_data::general_table_and_classes(&directory);
    classes.set_min_area(0);
    let options = SegmenterOptions { merge_regions: false, ..SegmenterOptions::default() };
    let segmenter = ColorSegmenter::new(table, classes, options);
    let mut segmentation = Segmentation::new();
    let frames = shared_data::read_frames(&directory);
    for (set, segmenter) in every_instruction_set::segmenters(&segmenter, "real frames, flood fill") {
        for (name, image) in shared_data::FRAMES.iter().zip(&frames) {
            segmenter.segment(image, &mut segmentation);
            let (naive, _) = flood_fill::flood_fill(segmentation.color_map(), image.width(), image.height());
            for color in 1..segmenter.classes().len() as u8 {
                let expected: Vec<_> =
                    flood_fill::largest_first(&naive, color).into_iter().map(|(_, region)| region).collect();
                let found: Vec<_> = segmentation.regions_of(color).map(flood_fill::as_naive).collect();
                assert_eq!(found, expected, "{set}, {name}, colour {color}");
            }
        }
    }
}

#[test]
fn a_table_learned_from_a_real_tables_labels_agrees_with_it_on_an_unseen_frame() {
    let Some(directory) = shared_data::aibo_data_dir("threshold learning") else { return };
    let (table, classes) = shared_data::general_table_and_classes(&directory);
    let teacher = ColorSegmenter::new(table, classes.clone(), SegmenterOptions::default());
    let mut segmentation = Segmentation::new();
    let frames = shared_data::read_frames(&directory);
    let mut learner = ThresholdLearner::new(TableBits::default(), classes.len(), UvOrder::Uv).unwrap();
    for frame in &frames[..3] {
        teacher.segment(frame, &mut segmentation);
        learner.add_image(frame, segmentation.color_map()).unwrap();
    }
    let learned =
        ColorSegmenter::new(learner.learn(DEFAULT_FALLOFF, &[]).unwrap(), classes, SegmenterOptions::default());
    let unseen = &frames[3];
    teacher.segment(unseen, &mut segmentation);
    let taught = segmentation.color_map().to_vec();
    learned.segment(unseen, &mut segmentation);
    let agreeing = taught.iter().zip(segmentation.color_map()).filter(|(a, b)| a == b).count();
    let agreement = agreeing as f64 / taught.len() as f64;
    println!("learned table agrees with 7general.tm on {:.2}% of the unseen frame", 100.0 * agreement);
    assert!(agreement >= 0.95, "agreement {agreement}");
}

const PINNED_MERGED: [&str; 4] = [
    "runs 4878; unsaturated 41 10105@(0,0)-(207,82)c(106.2,25.1) 758@(152,120)-(207,159)c(183.3,139.4) 593@(109,81)-(146,134)c(133.0,109.5); green 1 625@(106,115)-(138,145)c(123.4,131.9); yellow 0; orange 15 9888@(0,48)-(149,159)c(73.2,93.0) 2660@(144,47)-(199,134)c(168.7,80.6) 93@(142,135)-(147,159)c(144.9,146.6); pink 36 2230@(0,77)-(48,159)c(19.5,122.0) 250@(177,78)-(198,123)c(189.5,104.0) 151@(55,142)-(75,159)c(68.0,152.4); blue 6 914@(146,117)-(197,159)c(169.5,144.3) 730@(102,123)-(142,159)c(125.3,148.3) 40@(170,124)-(184,130)c(177.9,127.3)",
    "runs 6991; unsaturated 47 1985@(0,0)-(60,73)c(19.8,27.6) 1558@(0,66)-(26,159)c(11.0,115.5) 306@(155,133)-(179,159)c(169.6,147.4); green 0; yellow 0; orange 40 5775@(19,2)-(93,159)c(50.0,81.9) 4238@(84,0)-(179,159)c(120.0,54.9) 2841@(136,20)-(207,152)c(177.7,84.7); pink 65 8717@(98,0)-(207,159)c(149.7,97.6) 1192@(55,101)-(89,159)c(73.1,132.0) 282@(188,105)-(204,129)c(195.5,116.9); blue 2 9@(7,155)-(9,159)c(8.2,156.9) 9@(1,156)-(3,159)c(2.6,158.3)",
    "runs 6863; unsaturated 60 3471@(93,0)-(207,45)c(152.0,24.2) 3299@(8,92)-(112,159)c(68.1,130.9) 2127@(0,0)-(31,146)c(10.1,65.5); green 30 4391@(93,64)-(207,159)c(163.0,123.4) 1144@(7,91)-(51,155)c(31.7,122.9) 111@(110,102)-(121,129)c(116.1,114.2); yellow 1 10@(137,4)-(142,5)c(140.2,4.9); orange 15 3179@(44,36)-(162,115)c(120.6,71.9) 872@(13,8)-(41,102)c(28.1,42.1) 332@(146,33)-(196,61)c(172.4,49.6); pink 13 818@(9,0)-(66,26)c(40.0,11.1) 661@(51,48)-(124,59)c(88.8,53.8) 446@(120,102)-(141,134)c(131.6,118.7); blue 18 2363@(24,45)-(107,114)c(62.2,86.5) 915@(64,0)-(107,43)c(84.7,25.7) 589@(142,42)-(173,103)c(159.7,74.4)",
    "runs 5165; unsaturated 51 4294@(0,0)-(114,110)c(34.1,40.6) 3111@(111,0)-(207,59)c(175.8,28.5) 312@(92,0)-(130,18)c(114.6,6.2); green 23 9082@(2,65)-(199,159)c(94.3,126.8) 1933@(48,0)-(156,36)c(100.7,15.8) 285@(143,51)-(189,60)c(166.0,56.8); yellow 6 140@(36,40)-(68,59)c(51.7,50.9) 68@(77,48)-(99,53)c(88.2,50.5) 23@(69,44)-(80,47)c(75.8,45.9); orange 9 3237@(26,41)-(121,124)c(83.3,83.2) 1559@(144,56)-(198,128)c(171.1,93.2) 47@(19,46)-(27,57)c(23.0,52.6); pink 1 56@(0,73)-(6,86)c(2.6,81.0); blue 11 2011@(108,25)-(145,90)c(127.2,57.8) 1590@(169,61)-(207,131)c(194.0,104.4) 794@(42,57)-(73,120)c(59.9,90.6)",
];
