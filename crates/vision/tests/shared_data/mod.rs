//! Finding the real AIBO files of `../shared/data/aibo` (beside the project root; the variable
//! `CMPACK_AIBO_DATA` names another folder), which a fresh clone does not have: without them a test
//! reports itself skipped, on the terminal, except under CI, where their absence is a failure.

use std::io::Write;
use std::path::{Path, PathBuf};

use cmpack_vision::{ColorClasses, InputFormat, ThresholdTable, YuvImage, read_yuv_image};

/// The directory of real AIBO files, or `None` (after saying so) when it is absent outside CI.
pub fn aibo_data_dir(test_name: &str) -> Option<PathBuf> {
    let directory = std::env::var_os("CMPACK_AIBO_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/aibo"));
    if directory.is_dir() {
        return Some(directory);
    }
    if std::env::var("CI").is_ok_and(|value| value == "true") {
        panic!("{test_name}: {} is missing under CI", directory.display());
    }
    // Written to the stream itself, not through `eprintln!`, which the test harness captures and
    // shows only for a failing test: a user running `cargo test` sees which tests checked nothing.
    let _ = writeln!(std::io::stderr(), "SKIPPED {test_name}: {} is absent", directory.display());
    None
}

/// The four real ERS-7 frames.
#[allow(dead_code)]
pub const FRAMES: [&str; 4] = ["ers7-frame1.png", "ers7-frame2.png", "ers7-frame3.png", "ers7-frame4.png"];

/// The threshold table and colour classes the real frames are segmented with: `7general.tm` and
/// `default.col` of `directory`.
#[allow(dead_code)]
pub fn general_table_and_classes(directory: &Path) -> (ThresholdTable, ColorClasses) {
    let table = ThresholdTable::read_tm(&directory.join("7general.tm")).unwrap();
    (table, ColorClasses::read_col(&directory.join("default.col")).unwrap())
}

/// The four real ERS-7 frames of `directory` (Y, U, V in PNG), in the order of [`FRAMES`].
#[allow(dead_code)]
pub fn read_frames(directory: &Path) -> Vec<YuvImage> {
    FRAMES.iter().map(|name| read_yuv_image(&directory.join(name), InputFormat::YuvPng, None).unwrap()).collect()
}
