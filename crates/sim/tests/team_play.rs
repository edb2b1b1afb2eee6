//! Scenarios of the CMPack team in the match simulator (modelled perception, every robot's whole
//! stack otherwise): the primary attacker picked up and a supporter taking its role; two primary
//! attackers at once with a lossy network, with and without hysteresis (both printed); the goalie
//! clearing a ball rolled into its zone; and damaged, foreign and stray messages counted and
//! ignored.

use cmpack_behavior::{GameState, Role, encode};
use cmpack_field::Field;
use cmpack_geometry::{Point2, Vector2};
use cmpack_sim::referee::TeamSide;
use cmpack_sim::simulated_match::{MatchSetup, Perception, SimulatedMatch, TeamPlay};

/// A match of the CMPack team (home) against chasers, `away` robots of them, with modelled
/// perception; `adjust` changes the setup.
fn cmpack_match(away: u8, seed: u64, adjust: impl FnOnce(&mut MatchSetup)) -> SimulatedMatch {
    let players =
        (1..=4).map(|player| (TeamSide::Home, player)).chain((1..=away).map(|player| (TeamSide::Away, player)));
    let mut setup = MatchSetup::with_players(players.collect(), seed);
    setup.teams = [TeamPlay::Cmpack, TeamPlay::Chasers];
    setup.perception = Perception::modelled();
    adjust(&mut setup);
    let mut game = SimulatedMatch::new(setup).expect("a valid match");
    while game.referee().state() != GameState::Playing {
        game.step().unwrap();
    }
    game
}

/// The home field players that play the primary attacker now.
fn attackers(game: &SimulatedMatch) -> Vec<u8> {
    game.players()
        .filter(|player| player.side == TeamSide::Home && !game.referee().is_penalised(player.side, player.player))
        .filter(|player| player.agent().team_role() == Role::PrimaryAttacker)
        .map(|player| player.player)
        .collect()
}

#[test]
fn a_supporter_takes_over_within_two_seconds_when_the_attacker_is_picked_up() {
    let mut game = cmpack_match(0, 11, |_| {});
    let started = game.time();
    while game.time() - started < 12.0 || attackers(&game).len() != 1 {
        assert!(game.time() - started < 60.0, "no single primary attacker in a minute");
        game.step().unwrap();
    }
    let striker = attackers(&game)[0];
    game.pick_up(TeamSide::Home, striker);
    let picked_up = game.time();
    while attackers(&game).is_empty() {
        assert!(game.time() - picked_up < 2.0, "no supporter took over within 2 s of player {striker}'s pick-up");
        game.step().unwrap();
    }
    assert!(!attackers(&game).contains(&striker));
}

#[test]
fn the_record_keeps_each_supporters_plan_while_it_supports() {
    let mut game = cmpack_match(4, 3, |_| {});
    game.play(20.0, |_| {}).unwrap();
    let (mut supporting, mut planned) = (0, 0);
    for robot in game.record().frames.iter().flat_map(|frame| &frame.robots) {
        let Some(support) = &robot.support else { continue };
        planned += 1;
        assert_eq!(robot.truth.team, TeamSide::Home, "the chasers have no potential fields");
        assert_eq!(robot.role, format!("{} supporter", support.role), "a plan only under its own role");
        let field = Field::default();
        for [x, y] in [support.ball, support.target].into_iter().chain(support.teammates.iter().copied()) {
            assert!(x.is_finite() && y.is_finite() && field.within_walls(x, y), "({x}, {y})");
        }
        supporting += usize::from(support.attacker.is_some());
    }
    let supporter_frames = game
        .record()
        .frames
        .iter()
        .flat_map(|frame| &frame.robots)
        .filter(|robot| robot.role.ends_with("supporter"))
        .count();
    // The others: a supporter recovering a ball near it, or searching for one it does not know.
    assert!(planned * 2 >= supporter_frames && planned > 100, "{planned} plans in {supporter_frames} frames");
    assert!(supporting * 2 > planned, "most plans know where the attacker is: {supporting} of {planned}");
}

/// The share of the frames of `seconds` of play in which two home robots play the primary attacker.
fn two_attackers_share(game: &mut SimulatedMatch, seconds: f64) -> f64 {
    let (started, mut frames, mut doubled) = (game.time(), 0, 0);
    while game.time() - started < seconds {
        game.step().unwrap();
        if game.referee().state() == GameState::Playing {
            frames += 1;
            doubled += usize::from(attackers(game).len() >= 2);
        }
    }
    doubled as f64 / frames as f64
}

#[test]
fn with_a_third_of_the_messages_lost_two_attackers_are_rare() {
    // Hysteresis off: no hold and no incumbent's bonus in the bids.
    let lossy = |hysteresis: bool| {
        move |setup: &mut MatchSetup| {
            setup.network.loss = 0.3;
            if !hysteresis {
                setup.team_play.roles.hold = 0.0;
                setup.team_play.roles.bids.incumbent_bonus = 0.0;
            }
        }
    };
    let with_hysteresis = two_attackers_share(&mut cmpack_match(4, 3, lossy(true)), 120.0);
    let without = two_attackers_share(&mut cmpack_match(4, 3, lossy(false)), 120.0);
    println!(
        "two primary attackers at once: {:.2}% with hysteresis, {:.2}% without",
        with_hysteresis * 100.0,
        without * 100.0
    );
    assert!(with_hysteresis < 0.02, "{with_hysteresis}");
    assert!(without > with_hysteresis * 1.5, "{without} without hysteresis, {with_hysteresis} with it");
}

#[test]
fn the_goalie_clears_a_ball_rolled_into_its_zone() {
    let mut game = cmpack_match(0, 5, |setup| setup.players.retain(|&(_, player)| player == 1));
    for _ in 0..250 {
        game.step().unwrap();
    }
    game.place_ball(Point2::new(-1.5, 0.35), Vector2::new(-0.5, 0.0));
    let rolled = game.time();
    let zone_front = -Field::default().half_length() + Field::default().lines.penalty_area_depth;
    let mut entered = false;
    loop {
        game.step().unwrap();
        let ball = game.ball();
        entered |= ball.x < zone_front;
        if entered && ball.x > zone_front + 0.2 {
            break;
        }
        assert!(game.time() - rolled < 30.0, "the ball was not cleared in 30 s: it is at {ball:?}");
    }
    assert!(!game.goal_scored(), "the ball was cleared, not let in");
}

#[test]
fn damaged_foreign_and_stray_messages_are_counted_and_ignored() {
    let mut game = cmpack_match(0, 2, |_| {});
    for _ in 0..250 {
        game.step().unwrap();
    }
    let heard_before: Vec<usize> =
        game.players().map(|player| player.agent().teammates().current(game.time(), 10.0).count()).collect();
    let mut foreign = encode_from(&game, 7);
    foreign[3] = 9;
    let mut damaged = encode_from(&game, 3);
    damaged[15] ^= 0x40;
    for bytes in [&b"hello"[..], &[0u8; 200][..], &foreign[..8], &foreign[..], &damaged[..]] {
        game.transmit_stray(TeamSide::Home, bytes);
    }
    for _ in 0..50 {
        game.step().unwrap();
    }
    for (player, before) in game.players().zip(heard_before) {
        let rejected = player.agent().rejected();
        assert!(rejected.total() >= 3, "player {}: {rejected:?}", player.player);
        assert!(rejected.not_a_team_packet + rejected.oversized + rejected.truncated >= 1);
        let mut heard = player.agent().teammates().current(game.time(), 10.0);
        let planted = Point2::new(1.0, 1.0);
        assert!(
            heard
                .all(|known| (1..=4).contains(&known.packet.player) && known.packet.robot_to_field.origin() != planted),
            "player {}: no stranger joined the team and no damaged packet moved a teammate",
            player.player
        );
        assert_eq!(player.agent().teammates().current(game.time(), 10.0).count(), before);
    }
}

/// A well-formed packet of the home team from player `player`, far off where anyone is.
fn encode_from(game: &SimulatedMatch, player: u8) -> Vec<u8> {
    let packet = cmpack_behavior::TeamPacket {
        team: TeamSide::Home.team_number(),
        player,
        sequence: 1,
        sent_at: game.time(),
        robot_to_field: cmpack_geometry::Isometry2::new(1.0, 1.0, 0.0),
        pose_uncertainty: cmpack_behavior::PoseUncertainty {
            position_covariance: cmpack_geometry::nalgebra::Matrix2::identity() * 0.01,
            heading_variance: 0.01,
        },
        ball: None,
        sees_ball: false,
        goalie: false,
        penalised: false,
        role: Role::PrimaryAttacker,
    };
    encode(&packet).to_vec()
}
