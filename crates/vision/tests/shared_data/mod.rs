//! Finding the real AIBO files of `../shared/data/aibo` (beside the project root), which a fresh
//! clone does not have: without them a test reports itself skipped, except under CI, where their
//! absence is a failure.

use std::path::PathBuf;

/// The directory of real AIBO files, or `None` (after saying so) when it is absent outside CI.
pub fn aibo_data_dir(test_name: &str) -> Option<PathBuf> {
    let directory = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/aibo");
    if directory.is_dir() {
        return Some(directory);
    }
    if std::env::var("CI").is_ok_and(|value| value == "true") {
        panic!("{test_name}: {} is missing under CI", directory.display());
    }
    eprintln!("{test_name}: skipped, {} is absent", directory.display());
    None
}

/// The four real ERS-7 frames.
#[allow(dead_code)]
pub const FRAMES: [&str; 4] = ["ers7-frame1.png", "ers7-frame2.png", "ers7-frame3.png", "ers7-frame4.png"];
