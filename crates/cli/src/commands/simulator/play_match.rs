//! `cmpack match`: plays a match (by default the CMPack team against the baseline chasers) with
//! every robot running the whole stack (rendered camera frames through the vision or modelled
//! percepts, PCBL, the world model, its team's play, the motion system) in the simulator, showing
//! its progress; prints the score and each robot's numbers, and writes the replay, its page and
//! the result when asked.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use cmpack_behavior::potential_fields::PotentialParameters;
use cmpack_behavior::team_play::TeamPlayParameters;
use cmpack_sim::referee::{RefereeEvent, TeamSide};
use cmpack_sim::replay::{Replay, ReplayHeader, write_replay};
use cmpack_sim::simulated_match::{MatchSetup, Perception, PlayerId, PlayerStats, SimulatedMatch, TeamPlay};
use serde::Serialize;

use super::player_table::print_players;
use super::view::write_page;
use crate::commands::eval::localization::PerceptionChoice;
use crate::output::{check_distinct, check_output_path, say, write_atomically};
use crate::progress::templated_bar;
use crate::values::{number_above, parse_player, seed, whole_number};

/// A team's play, as the command line names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TeamChoice {
    /// The CMPack team: roles by bids, the primary attacker traps, turns and kicks, the supporters
    /// walk down their potential fields, the goalie keeps its zone.
    Cmpack,
    /// The baseline: every field player walks to the ball and kicks it at the goal; the goalie
    /// keeps its line.
    Chasers,
}

impl TeamChoice {
    /// The simulator's play.
    pub fn play(self) -> TeamPlay {
        match self {
            TeamChoice::Cmpack => TeamPlay::Cmpack,
            TeamChoice::Chasers => TeamPlay::Chasers,
        }
    }
}

/// The CMPack team's parameter files, instead of the built-in constants.
#[derive(Debug, Args)]
pub struct TeamPlayFiles {
    /// The CMPack team's constants (TOML; see config/behavior/team_play.toml).
    #[arg(long, value_name = "TEAM_PLAY.toml")]
    team_play: Option<PathBuf>,
    /// The CMPack supporters' potential fields (TOML; see config/behavior/potential_fields.toml).
    #[arg(long, value_name = "FIELDS.toml")]
    potential_fields: Option<PathBuf>,
}

impl TeamPlayFiles {
    /// Reads the files given into `setup`.
    pub fn apply(&self, setup: &mut MatchSetup) -> Result<()> {
        if let Some(path) = &self.team_play {
            setup.team_play = TeamPlayParameters::from_toml_file(path)?;
        }
        if let Some(path) = &self.potential_fields {
            setup.potential = PotentialParameters::from_toml_file(path)?;
        }
        Ok(())
    }
}

/// The longest half the commands take, minutes.
const MAX_HALF_MINUTES: f64 = 60.0;

/// The teams, the half and the team play's files, as `match` and `tournament` both take them.
#[derive(Debug, Args)]
pub struct MatchChoices {
    /// The home team's play (red, kicks off first).
    #[arg(long, value_enum, default_value_t = TeamChoice::Cmpack)]
    home: TeamChoice,
    /// The away team's play (blue).
    #[arg(long, value_enum, default_value_t = TeamChoice::Chasers)]
    away: TeamChoice,
    /// Length of a half, minutes (two halves are played).
    #[arg(long, default_value_t = 10.0, allow_hyphen_values = true, value_parser = number_above(0.0, MAX_HALF_MINUTES))]
    half_minutes: f64,
    /// Robots a side, 1 to 4 (player 1, the goalie, always plays).
    #[arg(long, default_value_t = 4, allow_hyphen_values = true, value_parser = whole_number::<u8>(1, 4))]
    players: u8,
    #[command(flatten)]
    files: TeamPlayFiles,
}

impl MatchChoices {
    /// The setup of a match with `seed` and `perception`; a half's length out of range, or a
    /// parameter file that cannot be read, is an error naming it.
    pub fn setup(&self, seed: u64, perception: PerceptionChoice) -> Result<MatchSetup> {
        let half = self.half_minutes;
        let players =
            TeamSide::BOTH.into_iter().flat_map(|side| (1..=self.players).map(move |player| (side, player))).collect();
        let mut setup = MatchSetup::with_players(players, seed);
        setup.teams = [self.home.play(), self.away.play()];
        self.files.apply(&mut setup)?;
        setup.referee.half_duration = half * 60.0;
        setup.perception = match perception {
            PerceptionChoice::Rendered => Perception::Rendered,
            PerceptionChoice::Modelled => Perception::modelled(),
        };
        Ok(setup)
    }
}

/// Plays a match in the simulator.
#[derive(Debug, Args)]
pub struct MatchArgs {
    #[command(flatten)]
    choices: MatchChoices,
    /// Seed of every random stream (the walks' slip, camera noise, the network).
    #[arg(long, default_value_t = 0, allow_hyphen_values = true, value_parser = seed)]
    seed: u64,
    /// How the robots perceive: each camera frame rendered and run through the whole vision, or the
    /// vision's reports drawn from the truth with the fitted noise.
    #[arg(long, value_enum, default_value = "rendered")]
    perception: PerceptionChoice,
    /// Threads the robots run on [default: one per core].
    #[arg(long, allow_hyphen_values = true, value_parser = whole_number::<u16>(1, 256))]
    threads: Option<u16>,
    /// Writes the replay: at 25 Hz the truth and every robot's belief, the messages, the referee's
    /// calls (see `cmpack replay`).
    #[arg(short, long, value_name = "MATCH.replay")]
    output: Option<PathBuf>,
    /// Writes the match's page to watch in a browser (as `cmpack view` writes it from the replay).
    #[arg(long, value_name = "MATCH.html")]
    html: Option<PathBuf>,
    /// Writes the result as JSON: teams, seed, score, the referee's events and each robot's numbers.
    #[arg(long, value_name = "RESULT.json")]
    json: Option<PathBuf>,
    /// Records this robot's camera, e.g. `home:3` (rendered perception only): the replay keeps
    /// each of its frames' colour classes and what its vision recognised, and the page shows them.
    #[arg(long, value_name = "TEAM:PLAYER", value_parser = parse_player)]
    record_camera: Option<PlayerId>,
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
        let mut setup = self.choices.setup(self.seed, self.perception)?;
        if let Some(id) = self.record_camera {
            if setup.perception != Perception::Rendered {
                bail!("--record-camera: a camera is recorded only with --perception rendered");
            }
            if id.player > self.choices.players {
                bail!(
                    "--record-camera: player {} does not play, only players 1 to {}",
                    id.player,
                    self.choices.players
                );
            }
            if self.output.is_none() && self.html.is_none() {
                bail!("--record-camera: the camera is kept in the replay or the page: give -o or --html");
            }
            setup.record_camera = Some(id);
        }
        if let Some(path) = &self.json {
            check_output_path(path, "--json")?;
        }
        if let Some(path) = &self.output {
            check_output_path(path, "--output")?;
        }
        if let Some(path) = &self.html {
            check_output_path(path, "--html")?;
            for (other, other_what) in [(&self.output, "--output"), (&self.json, "--json")] {
                if let Some(other) = other {
                    check_distinct(path, "--html", other, other_what)?;
                }
            }
        }
        let perception = setup.perception.name();
        let threads = match self.threads {
            Some(threads) => usize::from(threads),
            None => std::thread::available_parallelism().map_or(1, usize::from),
        };
        let started = Instant::now();
        let match_seconds = 2.0 * setup.referee.half_duration;
        let progress = templated_bar((match_seconds * 1000.0) as u64, "{bar:30} {msg}")?;
        let mut game = SimulatedMatch::new(setup)?;
        game.set_threads(threads)?;
        game.play(f64::INFINITY, |game| {
            let clock = game.referee().game_clock();
            let [home, away] = game.score();
            let speed = game.time() / started.elapsed().as_secs_f64().max(1e-9);
            progress.set_position((clock * 1000.0) as u64);
            progress.set_message(format!(
                "{:02}:{:02} of {:02}:{:02}  half {}  {home}-{away}  {speed:.1}x real time",
                (clock / 60.0) as u64,
                (clock % 60.0) as u64,
                (match_seconds / 60.0) as u64,
                (match_seconds % 60.0) as u64,
                game.referee().half()
            ));
        })?;
        progress.finish_and_clear();
        let wall = started.elapsed().as_secs_f64();
        let [home, away] = game.score();
        let (home_name, away_name) = (self.choices.home.play().name(), self.choices.away.play().name());
        say!("{home_name} (home, red) {home} - {away} {away_name} (away, blue) after {:.0} s", game.time());
        say!("{:.1} s wall clock, {:.1}x real time", wall, game.time() / wall);
        print_players(&game.player_stats())?;
        if self.output.is_some() || self.html.is_some() {
            let players = game.players().map(|player| player.id()).collect();
            let header =
                ReplayHeader::current(home_name, away_name, self.seed, perception, self.choices.half_minutes, players)
                    .with_potential_fields(game.setup().potential);
            let replay = Replay { header, record: game.record().clone(), players: game.player_stats() };
            if let Some(path) = &self.output {
                let mut bytes = Vec::new();
                write_replay(&mut bytes, &replay)?;
                write_atomically(path, &bytes)?;
            }
            if let Some(path) = &self.html {
                write_page(&replay, &game.setup().field, path)?;
            }
        }
        if let Some(path) = &self.json {
            let result = MatchResult {
                home: home_name,
                away: away_name,
                seed: self.seed,
                perception,
                half_minutes: self.choices.half_minutes,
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
