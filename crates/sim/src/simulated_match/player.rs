//! One robot in a match: its software (an agent with its team's behaviour), its body, its camera
//! (the renderer of its own view, or the modelled perception), its random stream, and the messages
//! waiting for it.

use cmpack_agent::{Actions, Agent, AgentSetup, CameraInput, Sensors, VisionPipeline};
use cmpack_behavior::{Behaviour, GameState, PlayerIdentity};
use cmpack_field::{Field, FieldColor};
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2};
use cmpack_motion::MotionStateKind;
use cmpack_vision::objects::Percepts;
use cmpack_vision::{SegmenterOptions, YuvImage};
use cmpack_world::RadialModel;
use rand_pcg::Pcg64Mcg;

use crate::SimError;
use crate::perception::ModelledPerception;
use crate::referee::TeamSide;
use crate::render::{RenderParameters, Renderer, RobotPlacement, Scene, Team, Viewer, shipped_segmenter};
use crate::simulated_match::team_frame::{gaussian_to_home, team_to_home};
use crate::simulated_match::{
    BallBelief, MatchSetup, Perception, PlayerId, PoseBelief, PostureFrame, RadialRecord, SupportRecord,
    recorded_covariance, recorded_length, recorded_variance,
};
use crate::{SimulatedRobot, StrikeContact, random_stream};

/// The uniform each team wears: home red, away blue.
pub fn uniform(side: TeamSide) -> (Team, FieldColor) {
    match side {
        TeamSide::Home => (Team::Red, FieldColor::Red),
        TeamSide::Away => (Team::Blue, FieldColor::Blue),
    }
}

/// The truth every robot's camera sees this frame: the ball and the robots on the field.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldTruth {
    /// The ball, home frame.
    pub ball: Point2<FieldFrame>,
    /// Each robot's team, pose (home frame) and whether it is on the field.
    pub robots: Vec<(TeamSide, Isometry2<Robot, FieldFrame>, bool)>,
}

/// What one motion frame of a player gave.
#[derive(Debug, Clone, PartialEq)]
pub struct PlayerStep {
    /// Where its walk takes it, home frame (before contacts).
    pub target: Isometry2<Robot, FieldFrame>,
    /// A kick's strike, if one came.
    pub strike: Option<StrikeContact>,
    /// True when a trap closed in this frame.
    pub catch: bool,
    /// The head's tilt, radians (a held ball stays held while it is pressed down) ...
    pub head_tilt: f64,
    /// ... or while a script is under way (a kick from the hold).
    pub motion_state: MotionStateKind,
    /// A team packet's bytes, if one is due.
    pub message: Option<Vec<u8>>,
}

/// How a robot's camera frames come to its software.
enum PlayerCamera {
    /// Rendered, for the agent's vision, into the same image every frame.
    Rendered(Box<(Renderer, YuvImage)>),
    /// Drawn from the truth as the vision would report it.
    Modelled(Box<ModelledPerception>),
}

/// What the camera gave on one frame.
enum CameraOutput<'a> {
    /// A rendered frame.
    Frame(&'a YuvImage),
    /// Modelled percepts.
    Percepts(Percepts),
}

impl CameraOutput<'_> {
    /// The agent's view of it.
    fn input(&self) -> CameraInput<'_> {
        match self {
            CameraOutput::Frame(image) => CameraInput::Frame(image),
            CameraOutput::Percepts(percepts) => CameraInput::Percepts(percepts),
        }
    }
}

/// One robot of a match.
pub struct MatchPlayer {
    /// Its team.
    pub side: TeamSide,
    /// Its player number.
    pub player: u8,
    agent: Agent,
    robot: SimulatedRobot,
    camera: PlayerCamera,
    rng: Pcg64Mcg,
    inbox: Vec<Vec<u8>>,
    own_field: Field,
}

impl MatchPlayer {
    /// Player `player` of `side` playing `behaviour`, standing at `robot_to_field` (home frame).
    pub fn new(
        setup: &MatchSetup,
        side: TeamSide,
        player: u8,
        robot_to_field: Isometry2<Robot, FieldFrame>,
        behaviour: Box<dyn Behaviour>,
    ) -> Result<Self, SimError> {
        let own_field = match side {
            TeamSide::Home => setup.field.clone(),
            TeamSide::Away => setup.field.seen_from_other_end(),
        };
        let agent_setup = AgentSetup {
            field: own_field.clone(),
            head: setup.body.head.clone(),
            observation_model: setup.observation_model,
            motion_model: setup.motion_model,
            pcbl: setup.pcbl,
            world: setup.world,
            radial: RadialModel::new(setup.radial)?,
            parameters: setup.agent,
        };
        let vision = VisionPipeline::new(
            shipped_segmenter(SegmenterOptions::default())?,
            setup.objects.clone(),
            setup.sonar,
            &own_field,
        )?;
        let identity = PlayerIdentity::numbered(side.team_number(), player);
        let agent = Agent::new(identity, uniform(side).1, agent_setup, vision, behaviour);
        Ok(Self {
            side,
            player,
            agent,
            robot: SimulatedRobot::new(robot_to_field, setup.slip)?,
            camera: match setup.perception {
                Perception::Rendered => PlayerCamera::Rendered(Box::new((
                    Renderer::new(RenderParameters::default()),
                    YuvImage::zeroed(1, 1).map_err(SimError::Frame)?,
                ))),
                Perception::Modelled { landmarks, objects } => {
                    PlayerCamera::Modelled(Box::new(ModelledPerception::new(
                        &setup.field,
                        landmarks,
                        objects,
                        &RenderParameters::default().robot_appearance,
                    )))
                }
            },
            rng: random_stream(setup.seed, 16 * side.index() as u64 + u64::from(player)),
            inbox: Vec::new(),
            own_field,
        })
    }

    /// Its team and number.
    pub fn id(&self) -> PlayerId {
        PlayerId { team: self.side, player: self.player }
    }

    /// The body.
    pub fn robot(&self) -> &SimulatedRobot {
        &self.robot
    }

    /// The software.
    pub fn agent(&self) -> &Agent {
        &self.agent
    }

    /// Puts the body somewhere (a placement, after contacts).
    pub fn place(&mut self, robot_to_field: Isometry2<Robot, FieldFrame>) {
        self.robot.place(robot_to_field);
    }

    /// Queues a message's bytes that arrived for this robot.
    pub fn receive(&mut self, message: Vec<u8>) {
        self.inbox.push(message);
    }

    /// One motion frame at `time`: on camera frames its view of `truth` is rendered or modelled; its
    /// software decides; its body moves.
    pub fn step(
        &mut self,
        time: f64,
        camera_frame: bool,
        truth: &FieldTruth,
        game_state: GameState,
        penalised: bool,
        field: &Field,
    ) -> Result<PlayerStep, SimError> {
        let seen = if camera_frame && !penalised {
            Some(look(&mut self.camera, &mut self.rng, &self.robot, truth, field)?)
        } else {
            None
        };
        let messages = std::mem::take(&mut self.inbox);
        let sensors = Sensors {
            time,
            camera: seen.as_ref().map(CameraOutput::input),
            posture: self.robot.posture(),
            head: self.robot.head(),
            body_odometry: self.robot.body_odometry(),
            motion_state: self.robot.motion_state(),
            messages: &messages,
            game_state,
            penalised,
        };
        let actions = self.agent.step(&sensors);
        let actions =
            if penalised { Actions { motion: cmpack_motion::MotionRequest::Stand, ..actions } } else { actions };
        self.robot.apply(&actions);
        let step = self.robot.step(time, field, &mut self.rng)?;
        Ok(PlayerStep {
            target: self.robot.robot_to_field(),
            strike: step.strike,
            catch: step.catch,
            head_tilt: self.robot.head().tilt(),
            motion_state: self.robot.motion_state(),
            message: actions.message,
        })
    }

    /// What the robot believes, in the home frame, as the record keeps it: its pose and its ball,
    /// with their covariances (a half turn leaves a covariance as it is).
    pub fn belief_in_home(&self) -> (Option<PoseBelief>, Option<BallBelief>) {
        let world = self.agent.world();
        let pose = world.robot().map(|estimate| {
            let pose = team_to_home(self.side) * estimate.robot_to_field();
            PoseBelief {
                pose: [pose.x(), pose.y(), pose.theta()].map(recorded_length),
                position_covariance: recorded_covariance(&estimate.position.covariance),
                heading_variance: recorded_variance(estimate.heading_variance),
            }
        });
        let ball = world.ball.belief().map(|belief| {
            let ball = gaussian_to_home(self.side, &belief.position);
            BallBelief {
                position: [ball.mean.x, ball.mean.y].map(recorded_length),
                covariance: recorded_covariance(&ball.covariance),
            }
        });
        (pose, ball)
    }

    /// The supporter's plan its last decision followed, as the record keeps it (home frame).
    pub fn support_record(&self) -> Option<SupportRecord> {
        self.agent.support_plan().map(|plan| SupportRecord::of_plan(self.side, plan))
    }

    /// Its radial model, as the record keeps it.
    pub fn radial_record(&self) -> RadialRecord {
        RadialRecord::of_model(&self.agent.world().radial)
    }

    /// How the body stands and where the head points, as the record keeps it.
    pub fn posture(&self) -> PostureFrame {
        let (posture, head) = (self.robot.posture(), self.robot.head());
        PostureFrame {
            body_height: recorded_length(posture.height()),
            body_pitch: recorded_length(posture.angle()),
            head_tilt: recorded_length(head.tilt()),
            head_pan: recorded_length(head.pan()),
            head_roll: recorded_length(head.roll()),
        }
    }

    /// The field as this robot's team sees it.
    pub fn own_field(&self) -> &Field {
        &self.own_field
    }
}

/// What the `camera` of `robot` gives of `truth`, its noise drawn from `rng`.
fn look<'a>(
    camera: &'a mut PlayerCamera,
    rng: &mut Pcg64Mcg,
    robot: &SimulatedRobot,
    truth: &FieldTruth,
    field: &Field,
) -> Result<CameraOutput<'a>, SimError> {
    let own_pose = robot.robot_to_field();
    let robots = truth
        .robots
        .iter()
        .filter(|(_, pose, on_field)| {
            *on_field && field.within_walls(pose.x(), pose.y()) && pose.origin().distance(&own_pose.origin()) > 1e-6
        })
        .map(|&(side, robot_to_field, _)| RobotPlacement { team: uniform(side).0, robot_to_field })
        .collect();
    let viewer = Viewer { robot_to_field: own_pose, posture: robot.posture(), head: robot.head() };
    let (x, y) = (truth.ball.x, truth.ball.y);
    let ball = field.within_walls(x, y).then_some(truth.ball);
    let scene = Scene::new(field.clone(), robot.body().head.clone(), viewer, ball, robots)?;
    Ok(match camera {
        PlayerCamera::Rendered(rendered) => {
            let (renderer, image) = &mut **rendered;
            renderer.render_frame_into(&scene, rng, image).map_err(SimError::Frame)?;
            CameraOutput::Frame(image)
        }
        PlayerCamera::Modelled(modelled) => CameraOutput::Percepts(modelled.perceive(&scene, rng)),
    })
}
