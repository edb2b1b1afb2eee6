//! The referee's calls in short situations: goals and kick-offs alternate, a robot holding the
//! ball over 3 s and a field player in its own penalty area are penalised for 30 s and come back at
//! the halfway line, a ball that stops moving is put back in play, and the match runs two halves.

use cmpack_behavior::GameState;
use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::referee::{
    EventKind, PenaltyReason, Referee, RefereeCommand, RefereeParameters, RobotOnField, TeamSide,
};

const STEP: f64 = 0.008;

fn robot(side: TeamSide, player: u8, x: f64, y: f64, holding_ball: bool) -> RobotOnField {
    RobotOnField { side, player, robot_to_field: Isometry2::<Robot, FieldFrame>::new(x, y, 0.0), holding_ball }
}

/// Steps the referee from `from` for `seconds` with the ball and robots given by `scene`; every command.
fn run(
    referee: &mut Referee,
    from: f64,
    seconds: f64,
    scene: impl Fn(f64) -> (Point2<FieldFrame>, Vec<RobotOnField>),
) -> (f64, Vec<RefereeCommand>) {
    let mut commands = Vec::new();
    let steps = (seconds / STEP).round() as usize;
    for index in 1..=steps {
        let now = from + index as f64 * STEP;
        let (ball, robots) = scene(now);
        commands.extend(referee.step(now, ball, &robots));
    }
    (from + steps as f64 * STEP, commands)
}

fn kick_offs(referee: &Referee) -> Vec<TeamSide> {
    referee.events().iter().filter(|event| event.kind == EventKind::KickOff).filter_map(|event| event.team).collect()
}

#[test]
fn goals_and_kick_offs_alternate_and_robots_are_placed_for_each() {
    let field = Field::default();
    let mut referee = Referee::new(&field, RefereeParameters::default());
    let centre = |_| {
        (Point2::origin(), vec![robot(TeamSide::Home, 2, -0.5, 0.0, false), robot(TeamSide::Away, 2, 0.5, 0.0, false)])
    };
    let (now, commands) = run(&mut referee, 0.0, 4.0, centre);
    assert_eq!(referee.state(), GameState::Playing);
    assert_eq!(kick_offs(&referee), [TeamSide::Home]);
    assert!(commands.contains(&RefereeCommand::PlaceBall(Point2::origin())));
    assert_eq!(commands.iter().filter(|command| matches!(command, RefereeCommand::PlaceRobot { .. })).count(), 2);
    let home_scores = |_| (Point2::new(2.3, 0.0), Vec::new());
    let (now, _) = run(&mut referee, now, 0.1, home_scores);
    assert_eq!(referee.score(), [1, 0]);
    let (now, _) = run(&mut referee, now, 4.0, centre);
    assert_eq!(kick_offs(&referee), [TeamSide::Home, TeamSide::Away], "the team that conceded kicks off");
    let away_scores = |_| (Point2::new(-2.3, 0.1), Vec::new());
    let (now, _) = run(&mut referee, now, 0.1, away_scores);
    run(&mut referee, now, 4.0, centre);
    assert_eq!(referee.score(), [1, 1]);
    assert_eq!(kick_offs(&referee), [TeamSide::Home, TeamSide::Away, TeamSide::Home]);
}

#[test]
fn holding_the_ball_over_three_seconds_and_an_illegal_defender_are_penalised_for_thirty() {
    let field = Field::default();
    let mut referee = Referee::new(&field, RefereeParameters::default());
    let (now, _) = run(&mut referee, 0.0, 4.0, |_| (Point2::origin(), Vec::new()));
    assert_eq!(referee.state(), GameState::Playing);
    let start = now;
    let scene = move |now: f64| {
        let ball = Point2::new(0.3 + 0.1 * (now - start).sin(), 0.0);
        (
            ball,
            vec![
                robot(TeamSide::Home, 3, 0.2, 0.0, true),
                robot(TeamSide::Away, 2, 1.9, 0.1, false),
                robot(TeamSide::Away, 1, 2.0, 0.0, false),
            ],
        )
    };
    let (now, commands) = run(&mut referee, now, 3.5, scene);
    let penalties: Vec<_> = referee
        .events()
        .iter()
        .filter_map(|event| match event.kind {
            EventKind::Penalty { reason } => Some((reason, event.team, event.player, event.t - start)),
            _ => None,
        })
        .collect();
    assert_eq!(penalties.len(), 2, "{penalties:?}");
    assert_eq!(
        (penalties[0].0, penalties[0].1, penalties[0].2),
        (PenaltyReason::IllegalDefender, Some(TeamSide::Away), Some(2))
    );
    assert_eq!(
        (penalties[1].0, penalties[1].1, penalties[1].2),
        (PenaltyReason::BallHolding, Some(TeamSide::Home), Some(3))
    );
    assert!(penalties[1].3 > 3.0 && penalties[1].3 < 3.05, "held {} s", penalties[1].3);
    assert!(commands.contains(&RefereeCommand::TakeOff { side: TeamSide::Home, player: 3 }));
    assert!(referee.is_penalised(TeamSide::Home, 3));
    let (_, commands) = run(&mut referee, now, 30.0, scene);
    assert!(!referee.is_penalised(TeamSide::Home, 3));
    let back = commands.iter().find_map(|command| match command {
        RefereeCommand::PlaceRobot { side: TeamSide::Home, player: 3, robot_to_field } => Some(*robot_to_field),
        _ => None,
    });
    assert_eq!(back.map(|pose| pose.x()), Some(0.0), "back at the halfway line");
    assert!(referee.events().iter().any(|event| event.kind == EventKind::Returned && event.player == Some(3)));
}

#[test]
fn a_ball_that_stops_is_put_back_and_the_match_ends_after_two_halves() {
    let field = Field::default();
    let parameters = RefereeParameters { half_duration: 20.0, ..RefereeParameters::default() };
    let mut referee = Referee::new(&field, parameters);
    let still = |_| (Point2::new(1.6, 1.2), Vec::new());
    let (_, commands) = run(&mut referee, 0.0, 15.0, still);
    assert!(commands.contains(&RefereeCommand::PlaceBall(Point2::new(1.1, 0.725))), "{commands:?}");
    assert!(referee.events().iter().any(|event| event.kind == EventKind::BallPlacedBack));
    let clock = referee.game_clock();
    assert!(clock > 5.0 && clock < 15.0, "the clock stops while the teams get ready: {clock}");
    run(&mut referee, 15.0, 60.0, |now| (Point2::new(0.1 * (now * 3.0).sin(), 0.0), Vec::new()));
    assert_eq!(referee.state(), GameState::Finished);
    assert!((referee.game_clock() - 40.0).abs() < 0.02, "two halves of 20 s: {}", referee.game_clock());
    let kinds: Vec<EventKind> = referee
        .events()
        .iter()
        .map(|event| event.kind)
        .filter(|kind| !matches!(kind, EventKind::BallPlacedBack))
        .collect();
    assert_eq!(
        kinds,
        [
            EventKind::HalfStarted { half: 1 },
            EventKind::KickOff,
            EventKind::HalfEnded { half: 1 },
            EventKind::HalfStarted { half: 2 },
            EventKind::KickOff,
            EventKind::HalfEnded { half: 2 },
            EventKind::Finished
        ]
    );
    assert_eq!(kick_offs(&referee), [TeamSide::Home, TeamSide::Away], "the other team kicks off the second half");
}
