//! Short matches with every robot running the real stack in the loop, each camera frame rendered and
//! run through the vision or drawn as modelled percepts: a robot alone with the ball on the halfway
//! line scores, and the other team kicks off after, its radial model kept in the record (walls
//! seen through the visual sonar of rendered frames); a seed repeats its match exactly, to the
//! replay's bytes, whatever the number of threads.

use cmpack_behavior::GameState;
use cmpack_sim::referee::{EventKind, TeamSide};
use cmpack_sim::replay::{Replay, ReplayHeader, read_replay, write_replay};
use cmpack_sim::simulated_match::{MatchSetup, Perception, RADIAL_RECORD_EVERY, SimulatedMatch};

fn a_robot_alone_with_the_ball_on_the_halfway_line_scores_within_a_minute(perception: Perception) {
    let mut setup = MatchSetup::with_players(vec![(TeamSide::Home, 2)], 1);
    setup.perception = perception;
    let mut game = SimulatedMatch::new(setup).unwrap();
    while game.time() < 60.0 && !game.goal_scored() {
        game.step().unwrap();
    }
    let goal = game.referee().events().iter().find(|event| event.kind == EventKind::Goal).copied();
    let goal = goal.unwrap_or_else(|| panic!("no goal in 60 s; the ball is at {:?}", game.ball()));
    assert_eq!(goal.team, Some(TeamSide::Home));
    assert_eq!(game.score(), [1, 0]);
    let stats = game.player_stats();
    assert!(stats[0].ball_touches >= 1 && stats[0].goals == 1, "{stats:?}");
    assert!(stats[0].localization_error_mean_m.is_some_and(|error| error < 0.3), "{stats:?}");
    game.step().unwrap();
    assert_eq!(game.referee().state(), GameState::Ready, "after a goal the teams get ready for the kick-off");
    while game.referee().state() != GameState::Playing {
        assert!(game.time() < goal.t + 30.0, "no kick-off after the goal");
        game.step().unwrap();
    }
    let kick_offs: Vec<Option<TeamSide>> = game
        .referee()
        .events()
        .iter()
        .filter(|event| event.kind == EventKind::KickOff)
        .map(|event| event.team)
        .collect();
    assert_eq!(kick_offs, [Some(TeamSide::Home), Some(TeamSide::Away)], "the team that conceded kicks off");
    let frames = &game.record().frames;
    let radial_kept = |index: usize| frames[index].robots[0].radial.is_some();
    assert!((0..frames.len()).all(|index| radial_kept(index) == index.is_multiple_of(RADIAL_RECORD_EVERY)));
    let walls_remembered = frames
        .iter()
        .filter_map(|frame| frame.robots[0].radial.as_ref())
        .filter(|radial| radial.points_in_robot.get("wall").is_some_and(|points| points.len() >= 3))
        .count();
    match perception {
        Perception::Rendered => {
            assert!(walls_remembered * 2 > frames.len() / RADIAL_RECORD_EVERY, "{walls_remembered}")
        }
        Perception::Modelled { .. } => assert_eq!(walls_remembered, 0, "modelled percepts have no visual sonar"),
    }
}

#[test]
fn a_robot_alone_with_the_ball_scores_within_a_minute_seeing_rendered_frames() {
    a_robot_alone_with_the_ball_on_the_halfway_line_scores_within_a_minute(Perception::Rendered);
}

#[test]
fn a_robot_alone_with_the_ball_scores_within_a_minute_seeing_modelled_percepts() {
    a_robot_alone_with_the_ball_on_the_halfway_line_scores_within_a_minute(Perception::modelled());
}

/// Two a side for 6 s with `perception`: the replay on one thread, on two, and on one again agree.
fn a_seed_repeats_its_match_exactly_with_one_thread_or_two(perception: Perception) {
    let play = |threads: usize| {
        let players = vec![(TeamSide::Home, 1), (TeamSide::Home, 2), (TeamSide::Away, 1), (TeamSide::Away, 2)];
        let mut setup = MatchSetup::with_players(players, 7);
        setup.perception = perception;
        let mut game = SimulatedMatch::new(setup).unwrap();
        game.set_threads(threads).unwrap();
        game.play(6.0, |_| {}).unwrap();
        let ids = game.players().map(|player| player.id()).collect();
        let header = ReplayHeader::current("chasers", "chasers", 7, perception.name(), 10.0, ids);
        let replay = Replay { header, record: game.record().clone(), players: game.player_stats() };
        let mut bytes = Vec::new();
        write_replay(&mut bytes, &replay).unwrap();
        assert_eq!(read_replay(bytes.as_slice()).unwrap(), replay, "the replay reads back as it was");
        bytes
    };
    let one = play(1);
    assert!(one.len() > 10_000, "{} bytes", one.len());
    assert_eq!(one, play(2));
    assert_eq!(one, play(3), "three threads, one with a single robot");
    assert_eq!(one, play(1));
}

#[test]
fn a_seed_repeats_its_rendered_match_exactly_with_one_thread_or_two() {
    a_seed_repeats_its_match_exactly_with_one_thread_or_two(Perception::Rendered);
}

#[test]
fn a_seed_repeats_its_modelled_match_exactly_with_one_thread_or_two() {
    a_seed_repeats_its_match_exactly_with_one_thread_or_two(Perception::modelled());
}

#[test]
fn a_camera_is_recorded_only_for_a_playing_robot_seeing_rendered_frames() {
    use cmpack_sim::simulated_match::PlayerId;
    let refused = |perception: Perception, player: u8| {
        let mut setup = MatchSetup::with_players(vec![(TeamSide::Home, 2)], 1);
        setup.perception = perception;
        setup.record_camera = Some(PlayerId { team: TeamSide::Home, player });
        SimulatedMatch::new(setup).err().map(|error| error.to_string())
    };
    assert_eq!(refused(Perception::Rendered, 3).as_deref(), Some("the recorded camera: home player 3 is not playing"));
    let modelled = refused(Perception::modelled(), 2);
    assert_eq!(modelled.as_deref(), Some("the recorded camera: only rendered perception has camera frames"));
    assert_eq!(refused(Perception::Rendered, 2), None);
}
