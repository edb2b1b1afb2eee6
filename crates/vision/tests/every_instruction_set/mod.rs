//! Running a test on every instruction set this processor has: the segmenter for each, and a
//! line for each set it lacks, written straight to standard error (past the test harness's
//! capture of `eprintln!`), so that a path that could not run shows in the test output. A missing
//! set is not a failure, in CI or not: the hardware decides what can run.

use std::collections::BTreeSet;
use std::io::Write;
use std::sync::Mutex;

use cmpack_vision::{ColorSegmenter, InstructionSet};

/// `segmenter` for each instruction set this processor runs, the portable one first, each with
/// its set; the others are reported as skipped by `test_name`.
#[allow(dead_code)]
pub fn segmenters(segmenter: &ColorSegmenter, test_name: &str) -> Vec<(InstructionSet, ColorSegmenter)> {
    InstructionSet::ALL
        .into_iter()
        .filter_map(|set| match segmenter.clone().with_instruction_set(set) {
            Ok(segmenter) => Some((set, segmenter)),
            Err(error) => {
                report_skipped(test_name, set, &error.to_string());
                None
            }
        })
        .collect()
}

/// Says, visibly and once a process for each test and set, that `test_name` could not run the
/// `set` path and why.
pub fn report_skipped(test_name: &str, set: InstructionSet, why: &str) {
    static REPORTED: Mutex<BTreeSet<(String, InstructionSet)>> = Mutex::new(BTreeSet::new());
    if !REPORTED.lock().unwrap_or_else(|poisoned| poisoned.into_inner()).insert((test_name.to_owned(), set)) {
        return;
    }
    let ci = std::env::var("CI").is_ok_and(|value| value == "true");
    let note = if ci { " (not a failure under CI: the hardware lacks it)" } else { "" };
    // Straight to the stream, not through `eprintln!`, which the harness captures.
    let _ = writeln!(std::io::stderr(), "{test_name}: skipped the {set} path: {why}{note}");
}
