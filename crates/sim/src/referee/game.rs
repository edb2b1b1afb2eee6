//! The referee: the game's states (initial, ready, set, playing, finished) over two halves, the
//! kick-offs and the restart after a goal, and the rules watched while the game is on (ball
//! holding, illegal defender, a stuck ball), with penalised robots out for a while and then back
//! at the halfway line. Every call is an event with its time.

use cmpack_behavior::GameState;
use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2};

use crate::referee::kick_off::{kick_off_pose, return_pose};
use crate::referee::rules::{StuckBallWatch, in_own_penalty_area, scoring_team};
use crate::referee::{EventKind, PenaltyReason, RefereeEvent, RefereeParameters, TeamSide};

/// The goalie's player number: it may stand in its own penalty area.
pub const GOALIE: u8 = 1;

/// A robot as the referee sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotOnField {
    /// Its team.
    pub side: TeamSide,
    /// Its player number (1 is the goalie).
    pub player: u8,
    /// Where it is, home field frame.
    pub robot_to_field: Isometry2<Robot, FieldFrame>,
    /// True while it holds the ball under its chin.
    pub holding_ball: bool,
}

/// What the referee has the simulator do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RefereeCommand {
    /// Put the ball here, still.
    PlaceBall(Point2<FieldFrame>),
    /// Put a robot here.
    PlaceRobot {
        /// Its team.
        side: TeamSide,
        /// Its player number.
        player: u8,
        /// Where.
        robot_to_field: Isometry2<Robot, FieldFrame>,
    },
    /// Take a penalised robot off the field.
    TakeOff {
        /// Its team.
        side: TeamSide,
        /// Its player number.
        player: u8,
    },
}

/// The referee of one match.
#[derive(Debug, Clone)]
pub struct Referee {
    parameters: RefereeParameters,
    field: Field,
    state: GameState,
    state_since: f64,
    half: u8,
    half_playing_time: f64,
    last_time: f64,
    kick_off: TeamSide,
    score: [u32; 2],
    penalised: Vec<(TeamSide, u8, f64)>,
    holding: Vec<(TeamSide, u8, f64)>,
    stuck: StuckBallWatch,
    events: Vec<RefereeEvent>,
}

impl Referee {
    /// A referee for a match on `field`, in the initial state at time 0; home kicks off first.
    pub fn new(field: &Field, parameters: RefereeParameters) -> Self {
        Self {
            parameters,
            field: field.clone(),
            state: GameState::Initial,
            state_since: 0.0,
            half: 1,
            half_playing_time: 0.0,
            last_time: 0.0,
            kick_off: TeamSide::Home,
            score: [0, 0],
            penalised: Vec::new(),
            holding: Vec::new(),
            stuck: StuckBallWatch::new(Point2::origin(), 0.0),
            events: Vec::new(),
        }
    }

    /// The game's state.
    pub fn state(&self) -> GameState {
        self.state
    }

    /// Goals of home and away.
    pub fn score(&self) -> [u32; 2] {
        self.score
    }

    /// The half being played (1 or 2).
    pub fn half(&self) -> u8 {
        self.half
    }

    /// Seconds of play so far over both halves: the clock stops outside play.
    pub fn game_clock(&self) -> f64 {
        f64::from(self.half - 1) * self.parameters.half_duration + self.half_playing_time
    }

    /// Every call so far, in time order.
    pub fn events(&self) -> &[RefereeEvent] {
        &self.events
    }

    /// True while the player is penalised.
    pub fn is_penalised(&self, side: TeamSide, player: u8) -> bool {
        self.penalised.iter().any(|&(s, p, _)| s == side && p == player)
    }

    fn call(&mut self, t: f64, kind: EventKind, team: Option<TeamSide>, player: Option<u8>) {
        self.events.push(RefereeEvent { t, kind, team, player });
    }

    fn enter(&mut self, state: GameState, now: f64) {
        self.state = state;
        self.state_since = now;
    }

    /// One motion frame at `now`: the ball is at `ball`, the robots (penalised ones included) at
    /// `robots`; what the simulator must do.
    pub fn step(&mut self, now: f64, ball: Point2<FieldFrame>, robots: &[RobotOnField]) -> Vec<RefereeCommand> {
        let elapsed = (now - self.last_time).max(0.0);
        self.last_time = now;
        let mut commands = Vec::new();
        let in_state = now - self.state_since;
        match self.state {
            GameState::Initial => {
                self.call(now, EventKind::HalfStarted { half: self.half }, None, None);
                self.enter(GameState::Ready, now);
            }
            GameState::Ready if in_state >= self.parameters.ready_duration => {
                self.place_for_kick_off(robots, &mut commands);
                self.stuck = StuckBallWatch::new(Point2::origin(), now);
                self.enter(GameState::Set, now);
            }
            GameState::Set if in_state >= self.parameters.set_duration => {
                self.call(now, EventKind::KickOff, Some(self.kick_off), None);
                self.enter(GameState::Playing, now);
            }
            GameState::Playing => self.watch_play(now, elapsed, ball, robots, &mut commands),
            GameState::Ready | GameState::Set | GameState::Finished => {}
        }
        self.return_penalised(now, ball, &mut commands);
        commands
    }

    fn place_for_kick_off(&self, robots: &[RobotOnField], commands: &mut Vec<RefereeCommand>) {
        commands.push(RefereeCommand::PlaceBall(Point2::origin()));
        for robot in robots.iter().filter(|robot| !self.is_penalised(robot.side, robot.player)) {
            let robot_to_field = kick_off_pose(&self.field, robot.side, robot.player, robot.side == self.kick_off);
            commands.push(RefereeCommand::PlaceRobot { side: robot.side, player: robot.player, robot_to_field });
        }
    }

    fn watch_play(
        &mut self,
        now: f64,
        elapsed: f64,
        ball: Point2<FieldFrame>,
        robots: &[RobotOnField],
        commands: &mut Vec<RefereeCommand>,
    ) {
        if let Some(scorer) = scoring_team(&self.field, ball) {
            self.score[scorer.index()] += 1;
            self.call(now, EventKind::Goal, Some(scorer), None);
            self.kick_off = scorer.other();
            self.holding.clear();
            self.enter(GameState::Ready, now);
            return;
        }
        for robot in robots {
            if self.is_penalised(robot.side, robot.player) {
                continue;
            }
            let since = self.holding_since(robot, now);
            let holding_too_long = since.is_some_and(|since| now - since > self.parameters.holding_limit);
            let illegal_defender =
                robot.player != GOALIE && in_own_penalty_area(&self.field, robot.side, robot.robot_to_field.origin());
            let reason = match (holding_too_long, illegal_defender) {
                (true, _) => Some(PenaltyReason::BallHolding),
                (false, true) => Some(PenaltyReason::IllegalDefender),
                (false, false) => None,
            };
            if let Some(reason) = reason {
                self.penalise(now, robot, reason, commands);
            }
        }
        let parameters = self.parameters;
        if self.stuck.stuck(ball, now, parameters.stuck_ball_distance, parameters.stuck_ball_time) {
            let spot = self.nearest_ball_spot(ball);
            commands.push(RefereeCommand::PlaceBall(spot));
            self.stuck = StuckBallWatch::new(spot, now);
            self.call(now, EventKind::BallPlacedBack, None, None);
        }
        self.half_playing_time += elapsed;
        if self.half_playing_time >= self.parameters.half_duration {
            self.call(now, EventKind::HalfEnded { half: self.half }, None, None);
            self.holding.clear();
            if self.half == 1 {
                self.half = 2;
                self.half_playing_time = 0.0;
                self.kick_off = TeamSide::Away;
                self.call(now, EventKind::HalfStarted { half: 2 }, None, None);
                self.enter(GameState::Ready, now);
            } else {
                self.call(now, EventKind::Finished, None, None);
                self.enter(GameState::Finished, now);
            }
        }
    }

    /// When the robot began holding the ball, if it holds it (kept up to date).
    fn holding_since(&mut self, robot: &RobotOnField, now: f64) -> Option<f64> {
        let known = self.holding.iter().position(|&(side, player, _)| side == robot.side && player == robot.player);
        match (robot.holding_ball, known) {
            (true, Some(index)) => Some(self.holding[index].2),
            (true, None) => {
                self.holding.push((robot.side, robot.player, now));
                Some(now)
            }
            (false, Some(index)) => {
                self.holding.remove(index);
                None
            }
            (false, None) => None,
        }
    }

    /// Takes robot `player` of `side` off the field at `now` for a penalty's time (picked up by
    /// hand); the commands that carry it out. A robot already penalised stays as it is.
    pub fn pick_up(&mut self, now: f64, side: TeamSide, player: u8) -> Vec<RefereeCommand> {
        let mut commands = Vec::new();
        if !self.is_penalised(side, player) {
            let robot = RobotOnField { side, player, robot_to_field: Isometry2::identity(), holding_ball: false };
            self.penalise(now, &robot, PenaltyReason::PickedUp, &mut commands);
        }
        commands
    }

    fn penalise(&mut self, now: f64, robot: &RobotOnField, reason: PenaltyReason, commands: &mut Vec<RefereeCommand>) {
        self.penalised.push((robot.side, robot.player, now + self.parameters.penalty_duration));
        self.holding.retain(|&(side, player, _)| side != robot.side || player != robot.player);
        commands.push(RefereeCommand::TakeOff { side: robot.side, player: robot.player });
        self.call(now, EventKind::Penalty { reason }, Some(robot.side), Some(robot.player));
    }

    fn return_penalised(&mut self, now: f64, ball: Point2<FieldFrame>, commands: &mut Vec<RefereeCommand>) {
        let (done, waiting): (Vec<_>, Vec<_>) = self.penalised.iter().partition(|&&(_, _, until)| now >= until);
        self.penalised = waiting;
        for (side, player, _) in done {
            let robot_to_field = return_pose(&self.field, ball);
            commands.push(RefereeCommand::PlaceRobot { side, player, robot_to_field });
            self.call(now, EventKind::Returned, Some(side), Some(player));
        }
    }

    /// The spot a stuck ball goes back to: the centre, or one of the four points halfway along
    /// each half, a quarter of the width in, whichever is nearest.
    fn nearest_ball_spot(&self, ball: Point2<FieldFrame>) -> Point2<FieldFrame> {
        let (x, y) = (self.field.half_length() / 2.0, self.field.half_width() / 2.0);
        [(0.0, 0.0), (x, y), (x, -y), (-x, y), (-x, -y)]
            .into_iter()
            .map(|(x, y)| Point2::new(x, y))
            .min_by(|a, b| a.distance(&ball).total_cmp(&b.distance(&ball)))
            .unwrap_or_default()
    }
}
