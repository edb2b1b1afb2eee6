//! `cmpack replay`: what a match's replay holds (`info`), and the replay as JSON lines for other
//! tools (`export`).

use std::fs::File;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use cmpack_sim::replay::{Replay, ReplaySummary, export_frames, read_replay};

use super::player_table::print_players;
use crate::output::{check_output_path, say, write_atomically};

/// What to do with a replay.
#[derive(Debug, Subcommand)]
pub enum ReplayCommand {
    /// Summarises a replay: the match, its score, what it recorded, each robot's numbers.
    Info(InfoArgs),
    /// Writes a replay as JSON lines for other tools (pandas, a notebook).
    ///
    /// One line a frame, `{"t", "ball": [x, y], "robots": [{"team", "player", "x", "y", "theta",
    /// "penalised"}...]}`, and one per referee event, `{"t", "event", "team", "player"}`, in the
    /// order of match time (home field frame, metres, radians).
    Export(ExportArgs),
}

/// The replay to summarise.
#[derive(Debug, Args)]
pub struct InfoArgs {
    /// A replay written by `cmpack match -o`.
    #[arg(value_name = "FILE")]
    replay: PathBuf,
}

/// The replay to export, and where to.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// A replay written by `cmpack match -o`.
    #[arg(value_name = "FILE")]
    replay: PathBuf,
    /// The JSON lines file to write.
    #[arg(short, long, value_name = "FRAMES.jsonl")]
    output: PathBuf,
}

impl ReplayCommand {
    /// Runs the chosen command.
    pub fn run(self) -> Result<()> {
        match self {
            ReplayCommand::Info(args) => info(&args),
            ReplayCommand::Export(args) => export(&args),
        }
    }
}

/// Reads the replay at `path`; errors name the file.
pub fn open_replay(path: &Path) -> Result<Replay> {
    let file = File::open(path).with_context(|| format!("{}: cannot open", path.display()))?;
    read_replay(file).with_context(|| format!("{}", path.display()))
}

fn info(args: &InfoArgs) -> Result<()> {
    let replay = open_replay(&args.replay)?;
    let header = &replay.header;
    let summary = ReplaySummary::of(&replay);
    say!("{}: cmpack replay, version {}", args.replay.display(), header.version);
    say!("{} (home, red) {} - {} {} (away, blue)", header.home, summary.score[0], summary.score[1], header.away);
    say!(
        "seed {}, {} perception, halves of {} min, {} robots",
        header.seed,
        header.perception,
        header.half_minutes,
        header.players.len()
    );
    say!(
        "{:.1} s of match time: {} frames at {} Hz, {} team messages sent",
        summary.duration_s,
        summary.frames,
        header.frame_rate,
        summary.messages
    );
    let calls: Vec<String> = summary.events.iter().map(|(name, count)| format!("{count} {name}")).collect();
    say!("referee: {}", if calls.is_empty() { "no calls".to_owned() } else { calls.join(", ") });
    if let Some(first) = replay.record.camera.first() {
        let (team, player) = (first.player.team.name(), first.player.player);
        say!("camera of {team} {player}: {} frames recorded", replay.record.camera.len());
    }
    print_players(&replay.players)?;
    Ok(())
}

fn export(args: &ExportArgs) -> Result<()> {
    check_output_path(&args.output, "--output")?;
    let replay = open_replay(&args.replay)?;
    let mut lines = Vec::new();
    let written = export_frames(&replay, &mut lines)?;
    write_atomically(&args.output, &lines)?;
    eprintln!("{}: {written} lines", args.output.display());
    Ok(())
}
