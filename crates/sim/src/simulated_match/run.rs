//! The match loop, one 8 ms motion frame at a time (DESIGN §3a): the referee's state and calls;
//! every robot's software and motion (in parallel, each with its own random stream, combined in
//! the robots' order); the bodies driven in the physics and stepped with the ball; the kicks'
//! strikes, the traps' catches and the holds let go; the team network; and, 25 times a second,
//! the record.

use cmpack_behavior::{Behaviour, GameState, decode};
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2, Vector2};
use cmpack_motion::MotionStateKind;
use rand_pcg::Pcg64Mcg;

use crate::{Network, SimError, random_stream};

/// The network's random stream (the robots' are numbered below it).
const NETWORK_STREAM: u64 = 1_000;
use crate::physics::FieldPhysics;
use crate::referee::{EventKind, Referee, RefereeCommand, RobotOnField, TeamSide, kick_off_pose};
use crate::simulated_match::player::{FieldTruth, MatchPlayer, PlayerStep};
use crate::simulated_match::squad::{FrameInputs, Squad};
use crate::simulated_match::stats::{PlayCounts, PlayerStats, player_stats};
use crate::simulated_match::{
    CameraFrame, MatchFrame, MatchRecord, MatchSetup, Perception, RADIAL_RECORD_EVERY, RobotFrame, RobotTruth,
    SentMessage, recorded_length,
};

/// The motion frame's period, seconds.
pub const MOTION_FRAME: f64 = 0.008;
/// The camera runs every this many motion frames (25 Hz).
pub const CAMERA_EVERY: u64 = 5;

/// A match being played.
pub struct SimulatedMatch {
    setup: MatchSetup,
    physics: FieldPhysics,
    referee: Referee,
    network: Network,
    network_rng: Pcg64Mcg,
    players: Squad,
    counts: Vec<PlayCounts>,
    last_touch: Option<usize>,
    tick: u64,
    record: MatchRecord,
}

impl SimulatedMatch {
    /// The match of `setup` between the two teams' plays, its robots at their kick-off places, the
    /// ball on the centre spot.
    pub fn new(setup: MatchSetup) -> Result<Self, SimError> {
        let plays = setup.teams;
        let behaviours = setup.clone();
        Self::with_behaviours(setup, move |side, _| plays[side.index()].behaviour(&behaviours))
    }

    /// The match of `setup` with each robot playing the behaviour `behaviour(team, player)` gives.
    pub fn with_behaviours(
        setup: MatchSetup,
        mut behaviour: impl FnMut(TeamSide, u8) -> Box<dyn Behaviour>,
    ) -> Result<Self, SimError> {
        for (index, &(side, player)) in setup.players.iter().enumerate() {
            if !(1..=4).contains(&player) || setup.players[..index].contains(&(side, player)) {
                return Err(SimError::Players(format!("{side:?} player {player} is out of 1 to 4 or listed twice")));
            }
        }
        if let Some(id) = setup.record_camera {
            if !setup.players.contains(&(id.team, id.player)) {
                let who = format!("{} player {} is not playing", id.team.name(), id.player);
                return Err(SimError::RecordCamera(who));
            }
            if setup.perception != Perception::Rendered {
                return Err(SimError::RecordCamera("only rendered perception has camera frames".to_owned()));
            }
        }
        let poses: Vec<Isometry2<Robot, FieldFrame>> = setup
            .players
            .iter()
            .map(|&(side, player)| kick_off_pose(&setup.field, side, player, side == TeamSide::Home))
            .collect();
        let players = setup
            .players
            .iter()
            .zip(&poses)
            .map(|(&(side, player), pose)| MatchPlayer::new(&setup, side, player, *pose, behaviour(side, player)))
            .collect::<Result<Vec<_>, _>>()?;
        let step_time = setup.physics.step_time(MOTION_FRAME);
        let physics = FieldPhysics::new(&setup.field, setup.physics, Point2::origin(), &poses, step_time);
        Ok(Self {
            referee: Referee::new(&setup.field, setup.referee),
            network: Network::new(setup.network),
            network_rng: random_stream(setup.seed, NETWORK_STREAM),
            counts: vec![PlayCounts::default(); players.len()],
            players: Squad::new(players),
            physics,
            last_touch: None,
            tick: 0,
            record: MatchRecord::default(),
            setup,
        })
    }

    /// Match time, seconds.
    pub fn time(&self) -> f64 {
        self.tick as f64 * MOTION_FRAME
    }

    /// The referee.
    pub fn referee(&self) -> &Referee {
        &self.referee
    }

    /// The robots, in the setup's order.
    pub fn players(&self) -> impl Iterator<Item = &MatchPlayer> {
        self.players.iter()
    }

    /// Robot `index` in the setup's order.
    pub fn player(&self, index: usize) -> &MatchPlayer {
        self.players.get(index)
    }

    /// Steps the robots on `threads` threads from now on (one by default; at most one a robot).
    /// The match is the same on any number.
    pub fn set_threads(&mut self, threads: usize) -> Result<(), SimError> {
        self.players.set_threads(threads, &self.setup.field).map_err(SimError::Threads)
    }

    /// Where the ball is.
    pub fn ball(&self) -> Point2<FieldFrame> {
        self.physics.ball_position()
    }

    /// The robot holding the ball, if one is: its team and player number.
    pub fn ball_holder(&self) -> Option<(TeamSide, u8)> {
        self.physics.holder().map(|index| (self.players.get(index).side, self.players.get(index).player))
    }

    /// The record so far.
    pub fn record(&self) -> &MatchRecord {
        &self.record
    }

    /// Each robot's numbers so far.
    pub fn player_stats(&self) -> Vec<PlayerStats> {
        (0..self.players.len()).filter_map(|index| player_stats(&self.record, index, &self.counts[index])).collect()
    }

    /// Plays motion frames until the referee calls the match finished or `seconds` have passed;
    /// `progress` is told after every camera frame.
    pub fn play(&mut self, seconds: f64, mut progress: impl FnMut(&Self)) -> Result<(), SimError> {
        while self.time() < seconds && self.referee.state() != GameState::Finished {
            self.step()?;
            if self.tick.is_multiple_of(CAMERA_EVERY) {
                progress(self);
            }
        }
        Ok(())
    }

    /// One motion frame.
    pub fn step(&mut self) -> Result<(), SimError> {
        self.tick += 1;
        let now = self.time();
        let ball = self.physics.ball_position();
        let on_field: Vec<RobotOnField> = self
            .players
            .iter()
            .enumerate()
            .map(|(index, player)| RobotOnField {
                side: player.side,
                player: player.player,
                robot_to_field: self.physics.robot_pose(index),
                holding_ball: self.physics.holder() == Some(index),
            })
            .collect();
        let goals_before = self.referee.score();
        let commands = self.referee.step(now, ball, &on_field);
        if self.referee.events().len() != self.record.events.len() {
            self.record.events = self.referee.events().to_vec();
        }
        self.credit_goals(goals_before);
        for command in commands {
            self.carry_out(command);
        }
        let penalised: Vec<bool> =
            self.players.iter().map(|player| self.referee.is_penalised(player.side, player.player)).collect();
        let truth = FieldTruth {
            ball: self.physics.ball_position(),
            robots: self
                .players
                .iter()
                .enumerate()
                .map(|(index, player)| (player.side, self.physics.robot_pose(index), !penalised[index]))
                .collect(),
        };
        let camera_frame = self.tick.is_multiple_of(CAMERA_EVERY);
        let inputs =
            FrameInputs { now, camera_frame, truth, state: self.referee.state(), penalised: penalised.clone() };
        let steps = self.players.step(inputs, &self.setup.field)?;
        if self.tick.is_multiple_of(u64::from(self.setup.physics.motion_frames_per_step)) {
            self.move_bodies(&steps, &penalised);
        }
        self.strike(&steps);
        self.catch(&steps);
        self.talk(now, &steps);
        if camera_frame {
            self.record_frame(now, &penalised);
            self.record_camera(now, &penalised);
        }
        Ok(())
    }

    fn credit_goals(&mut self, before: [u32; 2]) {
        let after = self.referee.score();
        for side in TeamSide::BOTH {
            if after[side.index()] > before[side.index()]
                && let Some(index) = self.last_touch.filter(|&index| self.players.get(index).side == side)
            {
                self.counts[index].goals += 1;
            }
        }
    }

    fn carry_out(&mut self, command: RefereeCommand) {
        match command {
            RefereeCommand::PlaceBall(at) => {
                self.physics.set_ball(at, Vector2::zeros());
                self.last_touch = None;
            }
            RefereeCommand::PlaceRobot { side, player, robot_to_field } => {
                if let Some(index) = self.index_of(side, player) {
                    self.physics.place_robot(index, &robot_to_field);
                    self.players.get_mut(index).place(robot_to_field);
                }
            }
            RefereeCommand::TakeOff { side, player } => {
                if let Some(index) = self.index_of(side, player) {
                    let bench = Isometry2::new(-1.6 + 0.45 * index as f64, -(self.setup.field.half_width() + 0.8), 0.0);
                    self.physics.place_robot(index, &bench);
                    self.players.get_mut(index).place(bench);
                }
            }
        }
    }

    fn index_of(&self, side: TeamSide, player: u8) -> Option<usize> {
        self.players.iter().position(|known| known.side == side && known.player == player)
    }

    fn move_bodies(&mut self, steps: &[PlayerStep], penalised: &[bool]) {
        let before: Vec<Isometry2<Robot, FieldFrame>> =
            (0..self.players.len()).map(|index| self.physics.robot_pose(index)).collect();
        for (index, step) in steps.iter().enumerate() {
            if !penalised[index] {
                self.physics.drive_robot(index, &step.target);
            }
        }
        self.physics.step();
        for (index, before) in before.iter().enumerate() {
            let after = self.physics.robot_pose(index);
            if !penalised[index] {
                self.counts[index].distance_walked += after.origin().distance(&before.origin());
            }
            self.players.get_mut(index).place(after);
        }
    }

    fn strike(&mut self, steps: &[PlayerStep]) {
        for (index, step) in steps.iter().enumerate() {
            if let Some(contact) = &step.strike {
                self.counts[index].kicks += 1;
                if self.physics.strike(index, contact) {
                    self.counts[index].touches += 1;
                    self.last_touch = Some(index);
                }
            }
        }
    }

    /// Traps that close on the ball catch it; a holder whose head comes up lets it go, unless a
    /// script is under way (a kick from the hold, whose strike sends the ball off).
    fn catch(&mut self, steps: &[PlayerStep]) {
        for (index, step) in steps.iter().enumerate() {
            if step.catch && self.physics.catch(index) {
                self.counts[index].touches += 1;
                self.last_touch = Some(index);
            }
        }
        if let Some(holder) = self.physics.holder()
            && steps[holder].head_tilt > self.setup.physics.hold_max_tilt
            && matches!(steps[holder].motion_state, MotionStateKind::Standing | MotionStateKind::Walking)
        {
            self.physics.let_go();
        }
    }

    fn talk(&mut self, now: f64, steps: &[PlayerStep]) {
        for (index, step) in steps.iter().enumerate() {
            if let Some(message) = &step.message {
                let id = self.players.get(index).id();
                // The record keeps what the sender meant to say (bytes it did not write as a packet
                // of its team still fly, and its teammates count them).
                if let Ok(packet) = decode(message, id.team.team_number()) {
                    self.record.messages.push(SentMessage::new(now, id, &packet));
                }
                self.broadcast(now, id.team, id.player, message);
            }
        }
        for (side, receiver, message) in self.network.deliver(now) {
            if let Some(index) = self.index_of(side, receiver) {
                self.players.get_mut(index).receive(message);
            }
        }
    }

    /// Sends `message` from player `sender` of `side` to its teammates on the field.
    fn broadcast(&mut self, now: f64, side: TeamSide, sender: u8, message: &[u8]) {
        let teammates: Vec<u8> =
            self.players.iter().filter(|player| player.side == side).map(|player| player.player).collect();
        self.network.send(now, side, sender, &teammates, message, &mut self.network_rng);
    }

    /// Puts `bytes` on the air for every robot of `side`, as if from a stranger (for tests of
    /// damaged and foreign messages); they are delivered like any message.
    pub fn transmit_stray(&mut self, side: TeamSide, bytes: &[u8]) {
        self.broadcast(self.time(), side, 0, bytes);
    }

    fn record_frame(&mut self, now: f64, penalised: &[bool]) {
        let ball = self.physics.ball_position();
        let radial_frame = self.record.frames.len().is_multiple_of(RADIAL_RECORD_EVERY);
        let robots = self
            .players
            .iter()
            .enumerate()
            .map(|(index, player)| {
                let pose = self.physics.robot_pose(index);
                let (belief, ball_belief) = player.belief_in_home();
                let seen = player.agent().world().ball.last_seen();
                RobotFrame {
                    truth: RobotTruth {
                        team: player.side,
                        player: player.player,
                        x: recorded_length(pose.x()),
                        y: recorded_length(pose.y()),
                        theta: recorded_length(pose.theta()),
                        penalised: penalised[index],
                    },
                    posture: player.posture(),
                    belief,
                    ball_belief,
                    sees_ball: seen.is_some_and(|seen| now - seen <= 0.1),
                    role: player.agent().role().to_owned(),
                    support: player.support_record(),
                    radial: radial_frame.then(|| player.radial_record()),
                }
            })
            .collect();
        self.record.frames.push(MatchFrame {
            t: now,
            ball: [ball.x, ball.y].map(recorded_length),
            ball_held_by: self.physics.holder().map(|index| self.players.get(index).id()),
            robots,
        });
    }

    /// The recorded robot's camera frame, when it looked in this frame (not while penalised).
    fn record_camera(&mut self, now: f64, penalised: &[bool]) {
        let Some(id) = self.setup.record_camera else { return };
        let Some(index) = self.index_of(id.team, id.player) else { return };
        let agent = self.players.get(index).agent();
        if let (false, Some(percepts)) = (penalised[index], agent.last_percepts()) {
            self.record.camera.push(CameraFrame::of_vision(now, id, agent.vision().segmentation(), percepts));
        }
    }

    /// Puts the ball at `at` (home frame), rolling at `velocity` (m/s), out of any hold: a scenario
    /// sets up its situation this way.
    pub fn place_ball(&mut self, at: Point2<FieldFrame>, velocity: Vector2<FieldFrame>) {
        self.physics.set_ball(at, velocity);
        self.last_touch = None;
    }

    /// Picks robot `player` of `side` up by hand: the referee takes it off for a penalty's time.
    pub fn pick_up(&mut self, side: TeamSide, player: u8) {
        for command in self.referee.pick_up(self.time(), side, player) {
            self.carry_out(command);
        }
        self.record.events = self.referee.events().to_vec();
    }

    /// What the match is played with.
    pub fn setup(&self) -> &MatchSetup {
        &self.setup
    }

    /// The goals so far: home, away.
    pub fn score(&self) -> [u32; 2] {
        self.referee.score()
    }

    /// True when a goal has been scored.
    pub fn goal_scored(&self) -> bool {
        self.referee.events().iter().any(|event| event.kind == EventKind::Goal)
    }
}
