//! A replay written as `cmpack view` makes its page, for the browser to open.

use std::path::{Path, PathBuf};
use std::process::Command;

use cmpack_sim::replay::{Replay, write_replay};

/// Writes `replay` into `directory` as `NAME.replay`, then its page as `NAME.html` with the
/// `cmpack view` command, and gives the page's path.
pub fn replay_page(replay: &Replay, directory: &Path, name: &str) -> PathBuf {
    let (replay_path, page) = (directory.join(format!("{name}.replay")), directory.join(format!("{name}.html")));
    let mut bytes = Vec::new();
    write_replay(&mut bytes, replay).unwrap();
    std::fs::write(&replay_path, bytes).unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_cmpack"))
        .args(["view", replay_path.to_str().unwrap(), "-o", page.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    page
}
