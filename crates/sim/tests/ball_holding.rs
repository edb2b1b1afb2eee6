//! A robot in a match traps the ball and holds it under its chin: held, the ball turns with the
//! robot until a kick sends it off; held longer than 3 s, the referee penalises the robot and the
//! ball is let go. The robot runs the whole stack with rendered camera frames; a scripted
//! behaviour (the chaser's approach, then the trap) decides.

use cmpack_behavior::{Behaviour, Chaser, ChaserParameters, Decision, Look, MotionIntent, Role, Situation};
use cmpack_field::Field;
use cmpack_geometry::Point2;
use cmpack_motion::{BodyVelocity, BuiltinScript, MotionStateKind};
use cmpack_sim::referee::{EventKind, PenaltyReason, TeamSide};
use cmpack_sim::simulated_match::{MOTION_FRAME, MatchSetup, SimulatedMatch};

/// Where a [`Trapper`] is in its play.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    Approaching,
    Holding { since: f64 },
    Kicking { seen_playing: bool },
    Chasing,
}

/// Approaches the ball as a chaser does; where the chaser would kick, traps it instead, then holds
/// it with the head down, turning at `turn` rad/s, and kicks it `kick_after` seconds after the trap
/// if that is given (the head kept down until the kick plays), chasing again after.
struct Trapper {
    chaser: Chaser,
    turn: f64,
    kick_after: Option<f64>,
    phase: Phase,
}

impl Trapper {
    fn new(turn: f64, kick_after: Option<f64>) -> Self {
        Self { chaser: Chaser::new(ChaserParameters::default()), turn, kick_after, phase: Phase::Approaching }
    }
}

impl Behaviour for Trapper {
    fn decide(&mut self, situation: &Situation) -> Decision {
        let hold = |motion| Decision { motion, look: Look::Hold };
        let chasing = self.chaser.decide(situation);
        let playing = situation.motion_state == MotionStateKind::Playing;
        match self.phase {
            Phase::Approaching if chasing.motion == MotionIntent::Play(BuiltinScript::ForwardKick) => {
                self.phase = Phase::Holding { since: situation.time };
                hold(MotionIntent::Play(BuiltinScript::Trap))
            }
            Phase::Holding { since } if self.kick_after.is_some_and(|after| situation.time - since >= after) => {
                self.phase = Phase::Kicking { seen_playing: false };
                hold(MotionIntent::Play(BuiltinScript::ForwardKick))
            }
            Phase::Holding { .. } => hold(MotionIntent::Walk(BodyVelocity::new(0.0, 0.0, self.turn))),
            Phase::Kicking { seen_playing: true } if !playing => {
                self.phase = Phase::Chasing;
                chasing
            }
            Phase::Kicking { seen_playing } => {
                self.phase = Phase::Kicking { seen_playing: seen_playing || playing };
                hold(MotionIntent::Play(BuiltinScript::ForwardKick))
            }
            Phase::Approaching | Phase::Chasing => chasing,
        }
    }

    fn role(&self) -> &'static str {
        match self.phase {
            Phase::Approaching => "approaching",
            Phase::Holding { .. } => "holding",
            Phase::Kicking { .. } => "kicking",
            Phase::Chasing => "chasing",
        }
    }

    fn team_role(&self) -> Role {
        Role::PrimaryAttacker
    }
}

/// A match of one home field player playing `trapper`, stepped until the ball is held or 30 s
/// have passed; the time it was caught.
fn match_until_caught(trapper: Trapper) -> (SimulatedMatch, f64) {
    let setup = MatchSetup::with_players(vec![(TeamSide::Home, 2)], 3);
    let mut trapper = Some(trapper);
    let mut game = SimulatedMatch::with_behaviours(setup, |_, _| Box::new(trapper.take().expect("one robot")))
        .expect("a valid match");
    while game.ball_holder().is_none() {
        assert!(game.time() < 30.0, "the trap never caught the ball; it is at {:?}", game.ball());
        game.step().unwrap();
    }
    assert_eq!(game.ball_holder(), Some((TeamSide::Home, 2)));
    let caught_at = game.time();
    (game, caught_at)
}

/// Where the ball sits under the chin of the match's only robot.
fn under_chin(game: &SimulatedMatch) -> Point2<cmpack_geometry::frames::Field> {
    let reach = MatchSetup::with_players(vec![], 0).physics.robot_front + Field::default().ball.radius();
    game.player(0).robot().robot_to_field() * Point2::new(reach, 0.0)
}

#[test]
fn a_held_ball_turns_with_the_robot_until_its_kick_sends_it_off() {
    let (mut game, caught_at) = match_until_caught(Trapper::new(1.5, Some(2.2)));
    let heading_at_catch = game.player(0).robot().robot_to_field().theta();
    let frames_per_step = MatchSetup::with_players(vec![], 0).physics.motion_frames_per_step;
    let mut turned = 0.0_f64;
    while game.ball_holder().is_some() {
        assert!(game.time() - caught_at < 3.0, "the kick never came");
        // The physics steps once every few motion frames: in between, the body has walked on and
        // the ball follows at the next step, so it is checked on the frames the physics stepped.
        let tick = (game.time() / MOTION_FRAME).round() as u64;
        if tick.is_multiple_of(u64::from(frames_per_step)) {
            let off_chin = game.ball().distance(&under_chin(&game));
            assert!(off_chin < 1e-6, "the held ball is under the chin: {off_chin} m off");
        }
        let heading = game.player(0).robot().robot_to_field().theta();
        turned = turned.max(cmpack_geometry::angle_difference(heading, heading_at_catch).abs());
        game.step().unwrap();
    }
    assert!(turned > 0.5, "the robot turned with the ball: {turned} rad");
    let kicked_from = game.ball();
    let released_at = game.time();
    while game.time() - released_at < 1.0 {
        game.step().unwrap();
    }
    assert!(game.ball().distance(&kicked_from) > 0.3, "the kick sent the ball off: {:?}", game.ball());
    assert!(!game.referee().events().iter().any(|event| matches!(event.kind, EventKind::Penalty { .. })));
}

#[test]
fn a_robot_that_holds_the_ball_three_seconds_is_penalised_and_lets_it_go() {
    let (mut game, caught_at) = match_until_caught(Trapper::new(0.0, None));
    let penalty = loop {
        let penalty = game.referee().events().iter().find(|event| matches!(event.kind, EventKind::Penalty { .. }));
        if let Some(penalty) = penalty.copied() {
            break penalty;
        }
        assert!(game.time() - caught_at < 4.0, "no penalty 4 s after the catch");
        assert!(game.ball_holder().is_some(), "the ball stays held with the head down");
        game.step().unwrap();
    };
    assert_eq!(penalty.kind, EventKind::Penalty { reason: PenaltyReason::BallHolding });
    assert_eq!((penalty.team, penalty.player), (Some(TeamSide::Home), Some(2)));
    let held_for = penalty.t - caught_at;
    assert!((3.0..3.1).contains(&held_for), "penalised after holding {held_for} s");
    game.step().unwrap();
    assert_eq!(game.ball_holder(), None, "taken off the field, the robot let the ball go");
    assert!(game.referee().is_penalised(TeamSide::Home, 2));
}
