//! The table of each robot's match numbers that `cmpack match` and `cmpack replay info` print.

use crate::output::say;
use cmpack_sim::referee::TeamSide;
use cmpack_sim::simulated_match::PlayerStats;

/// Prints one row per robot: distance walked, touches, kicks, goals, penalties, localization
/// error mean and 90th percentile, and how often it saw the ball.
pub fn print_players(players: &[PlayerStats]) -> anyhow::Result<()> {
    say!(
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
        say!(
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
    Ok(())
}
