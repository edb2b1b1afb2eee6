//! `cmpack view`: writes a match's replay as one self-contained HTML page that plays it (the
//! field, the robots, the ball, a followed robot's beliefs, the messages, the score and the calls).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use cmpack_field::Field;
use cmpack_sim::replay::Replay;
use cmpack_view::page_html;

use super::replay::open_replay;
use crate::output::{check_distinct, check_output_path, write_atomically};

/// The replay to watch, and the page to write.
#[derive(Debug, Args)]
pub struct ViewArgs {
    /// A replay written by `cmpack match -o`.
    #[arg(value_name = "MATCH.replay")]
    replay: PathBuf,
    /// The HTML page to write: open it in a browser, from the disk, offline.
    #[arg(short, long, value_name = "MATCH.html")]
    output: PathBuf,
}

impl ViewArgs {
    /// Reads the replay and writes its page.
    pub fn run(self) -> Result<()> {
        check_output_path(&self.output, "--output")?;
        check_distinct(&self.output, "--output", &self.replay, "the replay")?;
        let replay = open_replay(&self.replay)?;
        // The replay does not name its field: every match is played on the built-in one.
        write_page(&replay, &Field::default(), &self.output).with_context(|| format!("{}", self.replay.display()))?;
        eprintln!("{}: the match's page", self.output.display());
        Ok(())
    }
}

/// Writes the page of `replay`, played on `field`, to `path`.
pub fn write_page(replay: &Replay, field: &Field, path: &Path) -> Result<()> {
    let page = page_html(replay, field)?;
    write_atomically(path, page.as_bytes())
}
