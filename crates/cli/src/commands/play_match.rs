//! `cmpack match`: plays a match of the baseline chasers against themselves with every robot
//! running the whole stack (rendered camera frames through the vision or modelled percepts, PCBL,
//! the world model, the chasers' behaviour, the motion system) in the simulator, and prints the
//! score and each robot's numbers.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Result, bail};
use clap::Args;
use cmpack_sim::referee::{RefereeEvent, TeamSide};
use cmpack_sim::simulated_match::{MatchSetup, Perception, PlayerStats, SimulatedMatch};
use serde::Serialize;

use super::eval_localization::PerceptionChoice;
use crate::output::{check_output_path, write_atomically};

/// The longest half the command takes, minutes.
const MAX_HALF_MINUTES: f64 = 60.0;

/// Plays a match in the simulator.
#[derive(Debug, Args)]
pub struct MatchArgs {
    /// Seed of every random stream (the walks' slip, camera noise, the network).
    #[arg(long, default_value_t = 0, allow_hyphen_values = true)]
    seed: u64,
    /// Length of a half, minutes (two halves are played).
    #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
    half_minutes: f64,
    /// Robots a side, 1 to 4 (player 1, the goalie, always plays).
    #[arg(long, default_value_t = 4, allow_hyphen_values = true, value_parser = clap::value_parser!(u8).range(1..=4))]
    players: u8,
    /// How the robots perceive: each camera frame rendered and run through the whole vision, or the
    /// vision's reports drawn from the truth with the fitted noise.
    #[arg(long, value_enum, default_value = "rendered")]
    perception: PerceptionChoice,
    /// Threads the robots run on [default: one per core].
    #[arg(long, allow_hyphen_values = true, value_parser = clap::value_parser!(u16).range(1..=256))]
    threads: Option<u16>,
    /// Writes the result as JSON: teams, seed, score, the referee's events and each robot's numbers.
    #[arg(long, value_name = "RESULT.json")]
    json: Option<PathBuf>,
}

/// The `--json` document.
#[derive(Debug, Serialize)]
struct MatchResult<'a> {
    home: &'static str,
    away: &'static str,
    seed: u64,
    perception: &'static str,
    half_minutes: f64,
    score: [u32; 2],
    events: &'a [RefereeEvent],
    players: Vec<PlayerStats>,
}

impl MatchArgs {
    /// Plays the match, showing its progress, then prints and writes the result.
    pub fn run(self) -> Result<()> {
        if !(self.half_minutes.is_finite() && self.half_minutes > 0.0 && self.half_minutes <= MAX_HALF_MINUTES) {
            bail!("--half-minutes {}: must be more than 0 and at most {MAX_HALF_MINUTES}", self.half_minutes);
        }
        if let Some(path) = &self.json {
            check_output_path(path, "--json")?;
        }
        let players =
            TeamSide::BOTH.into_iter().flat_map(|side| (1..=self.players).map(move |player| (side, player))).collect();
        let mut setup = MatchSetup::with_players(players, self.seed);
        setup.referee.half_duration = self.half_minutes * 60.0;
        setup.perception = match self.perception {
            PerceptionChoice::Rendered => Perception::Rendered,
            PerceptionChoice::Modelled => Perception::modelled(),
        };
        let perception = setup.perception.name();
        let threads = self.threads.map_or(0, usize::from);
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build()?;
        let started = Instant::now();
        let game = pool.install(|| -> Result<SimulatedMatch> {
            let mut game = SimulatedMatch::new(setup)?;
            let mut next_report = 0.0;
            game.play(f64::INFINITY, |game| {
                if game.time() >= next_report {
                    next_report += 30.0;
                    let [home, away] = game.score();
                    let speed = game.time() / started.elapsed().as_secs_f64().max(1e-9);
                    eprintln!(
                        "{:>5.0} s  half {}  {home}-{away}  {speed:.1}x real time",
                        game.time(),
                        game.referee().half()
                    );
                }
            })?;
            Ok(game)
        })?;
        let wall = started.elapsed().as_secs_f64();
        let [home, away] = game.score();
        println!("chasers (home, red) {home} - {away} chasers (away, blue) after {:.0} s of play", game.time());
        println!("{:.1} s wall clock, {:.1}x real time", wall, game.time() / wall);
        print_players(&game.player_stats());
        if let Some(path) = &self.json {
            let result = MatchResult {
                home: "chasers",
                away: "chasers",
                seed: self.seed,
                perception,
                half_minutes: self.half_minutes,
                score: game.score(),
                events: &game.record().events,
                players: game.player_stats(),
            };
            let mut json = serde_json::to_vec_pretty(&result)?;
            json.push(b'\n');
            write_atomically(path, &json)?;
        }
        Ok(())
    }
}

fn print_players(players: &[PlayerStats]) {
    println!(
        "{:<5} {:>6} {:>10} {:>8} {:>6} {:>6} {:>9} {:>12} {:>11} {:>9}",
        "team",
        "player",
        "walked (m)",
        "touches",
        "kicks",
        "goals",
        "penalties",
        "loc mean (m)",
        "loc p90 (m)",
        "saw ball"
    );
    let metres = |value: Option<f64>| value.map_or("-".to_owned(), |metres| format!("{metres:.3}"));
    for stats in players {
        println!(
            "{:<5} {:>6} {:>10.1} {:>8} {:>6} {:>6} {:>9} {:>12} {:>11} {:>9}",
            match stats.team {
                TeamSide::Home => "home",
                TeamSide::Away => "away",
            },
            stats.player,
            stats.distance_walked_m,
            stats.ball_touches,
            stats.kicks,
            stats.goals,
            stats.penalties,
            metres(stats.localization_error_mean_m),
            metres(stats.localization_error_p90_m),
            stats.saw_ball_fraction.map_or("-".to_owned(), |fraction| format!("{:.0}%", 100.0 * fraction)),
        );
    }
}
