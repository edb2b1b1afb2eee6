//! `cmpack tournament`: plays many matches of one pairing in parallel, one JSON line per match,
//! and sums them up from the home team's side (the mean goal difference with its 95% confidence
//! interval, wins, draws, losses, goals, and how each team shared its time among its roles);
//! `cmpack tournament merge` sums up shards played apart.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use cmpack_sim::referee::TeamSide;
use cmpack_sim::tournament::{MatchOutcome, TournamentPlan, TournamentSummary, play_tournament};

use super::play_match::MatchChoices;
use crate::commands::eval::localization::PerceptionChoice;
use crate::output::{check_output_path, say, write_atomically};
use crate::progress::counting_bar;
use crate::values::{seed, whole_number};

/// The most matches one tournament plays.
const MAX_MATCHES: u64 = 100_000;

/// Plays a tournament (or one shard of it), or merges shards.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct TournamentArgs {
    /// Merges shards instead of playing.
    #[command(subcommand)]
    merge: Option<TournamentCommand>,
    #[command(flatten)]
    play: PlayArgs,
}

/// What besides playing the command does.
#[derive(Debug, Subcommand)]
enum TournamentCommand {
    /// Combines the results of shards (`--shard I/N` runs) into one summary; every match must
    /// appear once.
    Merge(MergeArgs),
}

/// The shards to merge.
#[derive(Debug, Args)]
struct MergeArgs {
    /// Result files written by `cmpack tournament -o`.
    #[arg(value_name = "RESULTS.jsonl", required = true)]
    results: Vec<PathBuf>,
    /// Writes the summary as JSON.
    #[arg(long, value_name = "SUMMARY.json")]
    summary: Option<PathBuf>,
}

/// The tournament to play.
#[derive(Debug, Args)]
struct PlayArgs {
    /// How many matches the whole tournament has (required; a shard plays its share).
    #[arg(long, allow_hyphen_values = true, value_parser = whole_number::<u64>(1, MAX_MATCHES))]
    matches: Option<u64>,
    #[command(flatten)]
    choices: MatchChoices,
    /// How the robots perceive (see `cmpack match --help`).
    #[arg(long, value_enum, default_value = "modelled")]
    perception: PerceptionChoice,
    /// Match `i` (from 0) is played with seed `SEED + i`.
    #[arg(long, default_value_t = 0, allow_hyphen_values = true, value_parser = seed)]
    seed: u64,
    /// Plays only shard I of N: the matches whose index leaves I - 1 when divided by N.
    #[arg(long, value_name = "I/N", value_parser = parse_shard, default_value = "1/1")]
    shard: (u64, u64),
    /// Threads the matches run on [default: one per core].
    #[arg(long, allow_hyphen_values = true, value_parser = whole_number::<u16>(1, 256))]
    threads: Option<u16>,
    /// Writes one JSON line per match (its seed, score, penalties and role shares).
    #[arg(short, long, value_name = "RESULTS.jsonl")]
    output: Option<PathBuf>,
    /// Writes the summary as JSON.
    #[arg(long, value_name = "SUMMARY.json")]
    summary: Option<PathBuf>,
}

/// `I/N` with 1 <= I <= N.
fn parse_shard(text: &str) -> Result<(u64, u64), String> {
    let expected = || format!("`{text}`: expected I/N, two whole numbers with 1 <= I <= N (1/4, 2/4, ...)");
    let (shard, shards) = text.split_once('/').ok_or_else(expected)?;
    let (shard, shards) = (shard.trim().parse::<u64>(), shards.trim().parse::<u64>());
    match (shard, shards) {
        (Ok(shard), Ok(shards)) if (1..=shards).contains(&shard) => Ok((shard, shards)),
        _ => Err(expected()),
    }
}

impl TournamentArgs {
    /// Plays, or merges.
    pub fn run(self) -> Result<()> {
        match self.merge {
            Some(TournamentCommand::Merge(merge)) => merge.run(),
            None => self.play.run(),
        }
    }
}

impl PlayArgs {
    fn run(self) -> Result<()> {
        let Some(matches) = self.matches else { bail!("--matches is required (how many matches to play)") };
        let setup = self.choices.setup(self.seed, self.perception)?;
        let Some(output) = &self.output else { bail!("--output is required (the results, one JSON line per match)") };
        check_output_path(output, "--output")?;
        if let Some(path) = &self.summary {
            check_output_path(path, "--summary")?;
        }
        let plan = TournamentPlan { setup, matches, first_seed: self.seed, shard: self.shard };
        let progress = counting_bar(plan.indices().len() as u64, "matches")?;
        let pool = rayon::ThreadPoolBuilder::new().num_threads(self.threads.map_or(0, usize::from)).build()?;
        let outcomes = pool.install(|| play_tournament(&plan, |_| progress.inc(1)))?;
        progress.finish_and_clear();
        let mut lines = Vec::new();
        for outcome in &outcomes {
            serde_json::to_writer(&mut lines, outcome)?;
            lines.push(b'\n');
        }
        write_atomically(output, &lines)?;
        report(&outcomes, self.summary.as_deref())
    }
}

impl MergeArgs {
    fn run(self) -> Result<()> {
        if let Some(path) = &self.summary {
            check_output_path(path, "--summary")?;
        }
        let mut outcomes: Vec<MatchOutcome> = Vec::new();
        let mut seen: BTreeMap<u64, String> = BTreeMap::new();
        for path in &self.results {
            let text = std::fs::read_to_string(path).with_context(|| format!("{}: cannot read", path.display()))?;
            for (number, line) in text.lines().enumerate().filter(|(_, line)| !line.trim().is_empty()) {
                let place = format!("{} line {}", path.display(), number + 1);
                let outcome: MatchOutcome = serde_json::from_str(line).with_context(|| {
                    format!("{place}: expected a match's result as `cmpack tournament -o` writes it")
                })?;
                if outcomes.first().is_some_and(|first| !first.same_tournament(&outcome)) {
                    bail!("{place}: a match of another tournament (other teams, perception or half length)");
                }
                if let Some(earlier) = seen.insert(outcome.index, place.clone()) {
                    bail!("{place}: match {} is already in {earlier}", outcome.index);
                }
                outcomes.push(outcome);
            }
        }
        report(&outcomes, self.summary.as_deref())
    }
}

/// Prints the summary and the role shares, and writes the summary when asked.
fn report(outcomes: &[MatchOutcome], summary_path: Option<&Path>) -> Result<()> {
    let Some(summary) = TournamentSummary::of(outcomes) else { bail!("no matches to sum up") };
    let [low, high] = summary.ci95;
    say!(
        "{} (home) against {} (away), {} matches: goal difference {:+.2} a match (95% CI {low:+.2} to {high:+.2})",
        summary.home,
        summary.away,
        summary.matches,
        summary.goal_difference_mean
    );
    say!(
        "{} won, {} drawn, {} lost; goals {} for, {} against",
        summary.wins,
        summary.draws,
        summary.losses,
        summary.goals_for,
        summary.goals_against
    );
    let n = outcomes.len() as f64;
    for side in TeamSide::BOTH {
        let mut shares: BTreeMap<&str, f64> = BTreeMap::new();
        let mut penalties: BTreeMap<&str, u32> = BTreeMap::new();
        for outcome in outcomes {
            let team = outcome.team(side);
            for (role, share) in &team.roles.shares {
                *shares.entry(role.as_str()).or_insert(0.0) += share / n;
            }
            for (reason, count) in &team.penalties {
                *penalties.entry(reason.as_str()).or_insert(0) += count;
            }
        }
        let two_attackers = outcomes.iter().map(|outcome| outcome.team(side).roles.two_attackers).sum::<f64>() / n;
        let shares: Vec<String> = shares.iter().map(|(role, share)| format!("{role} {:.0}%", share * 100.0)).collect();
        let penalties: Vec<String> = penalties.iter().map(|(reason, count)| format!("{reason} {count}")).collect();
        let side = match side {
            TeamSide::Home => "home",
            TeamSide::Away => "away",
        };
        say!(
            "{side}: roles {}; two primary attackers {:.1}% of play; penalties {}",
            shares.join(", "),
            two_attackers * 100.0,
            if penalties.is_empty() { "none".to_owned() } else { penalties.join(", ") }
        );
    }
    if let Some(path) = summary_path {
        let mut json = serde_json::to_vec_pretty(&summary)?;
        json.push(b'\n');
        write_atomically(path, &json)?;
    }
    Ok(())
}
