//! One robot's software, one motion frame at a time: odometry and the camera's frame in, through
//! vision, visual sonar, PCBL and the world model, to the behaviour's decision, out as a motion
//! request, head angles and, twice a second, a team packet; the teammates' packets feed the world
//! model and the behaviour, and the bytes that are not a good packet of the team are counted and
//! dropped.

use cmpack_aibo::{CameraModel, HeadGeometry};
use cmpack_behavior::team_play::SupportPlan;
use cmpack_behavior::{
    BallReport, Behaviour, HeardTeammates, PlayerIdentity, PoseUncertainty, RejectionCounts, Role, Situation,
    TeamPacket, decode, encode,
};
use cmpack_field::{Field, FieldColor};
use cmpack_localization::{LandmarkMap, Localizer, MotionModel, ObservationModel, Pcbl, PcblParameters, Start};
use cmpack_vision::objects::Percepts;
use cmpack_world::{RadialModel, SeenRobot, SharedBall, TeammateReport, WorldModel, WorldParameters};

use crate::script_latch::ScriptLatch;
use crate::{
    Actions, AgentParameters, CameraInput, PerceptLandmarks, Sensors, VisionPipeline, neck_ahead_of_body_centre,
    robot_odometry,
};

/// What an agent is built from, besides its behaviour and vision.
#[derive(Debug, Clone)]
pub struct AgentSetup {
    /// The field.
    pub field: Field,
    /// The head and camera.
    pub head: HeadGeometry,
    /// The localization's observation model.
    pub observation_model: ObservationModel,
    /// The localization's odometry noise.
    pub motion_model: MotionModel,
    /// PCBL's constants.
    pub pcbl: PcblParameters,
    /// The world model's constants.
    pub world: WorldParameters,
    /// The radial model, empty.
    pub radial: RadialModel,
    /// The agent's own constants.
    pub parameters: AgentParameters,
}

/// One robot's software.
pub struct Agent {
    identity: PlayerIdentity,
    uniform: FieldColor,
    setup: AgentSetup,
    vision: VisionPipeline,
    percept_landmarks: PerceptLandmarks,
    localizer: Pcbl,
    world: WorldModel,
    teammates: HeardTeammates,
    rejected: RejectionCounts,
    behaviour: Box<dyn Behaviour>,
    kicks: ScriptLatch,
    pitch: Option<f64>,
    next_message: f64,
    sequence: u16,
    last_sent: Option<TeamPacket>,
    last_percepts: Option<Percepts>,
}

impl Agent {
    /// The software of player `identity` in a team wearing `uniform`, not knowing where it starts.
    pub fn new(
        identity: PlayerIdentity,
        uniform: FieldColor,
        setup: AgentSetup,
        vision: VisionPipeline,
        behaviour: Box<dyn Behaviour>,
    ) -> Self {
        let map = LandmarkMap::from_field(&setup.field);
        let localizer =
            Pcbl::new(&setup.field, setup.observation_model, setup.motion_model, setup.pcbl, Start::Unknown);
        let world = WorldModel::new(&setup.field, setup.world, setup.radial.clone(), 0.0);
        Self {
            identity,
            uniform,
            percept_landmarks: PerceptLandmarks::new(&setup.field, &map),
            setup,
            vision,
            localizer,
            world,
            teammates: HeardTeammates::default(),
            rejected: RejectionCounts::default(),
            behaviour,
            kicks: ScriptLatch::default(),
            pitch: None,
            next_message: 0.0,
            sequence: 0,
            last_sent: None,
            last_percepts: None,
        }
    }

    /// Who the robot is.
    pub fn identity(&self) -> PlayerIdentity {
        self.identity
    }

    /// What its behaviour says it is doing (its role or state).
    pub fn role(&self) -> &'static str {
        self.behaviour.role()
    }

    /// The team role its behaviour says it plays.
    pub fn team_role(&self) -> Role {
        self.behaviour.team_role()
    }

    /// The supporter's plan its behaviour's last decision followed, if it was a supporter's.
    pub fn support_plan(&self) -> Option<&SupportPlan> {
        self.behaviour.support_plan()
    }

    /// Its vision (the last camera frame's segmentation is in it).
    pub fn vision(&self) -> &VisionPipeline {
        &self.vision
    }

    /// What its last camera frame showed (rendered or modelled), if it has seen one.
    pub fn last_percepts(&self) -> Option<&Percepts> {
        self.last_percepts.as_ref()
    }

    /// What it believes of the field.
    pub fn world(&self) -> &WorldModel {
        &self.world
    }

    /// What it heard from its teammates.
    pub fn teammates(&self) -> &HeardTeammates {
        &self.teammates
    }

    /// The bytes it received that were not a good team packet of its team, by reason.
    pub fn rejected(&self) -> &RejectionCounts {
        &self.rejected
    }

    /// One motion frame.
    pub fn step(&mut self, sensors: &Sensors) -> Actions {
        let pitch = sensors.posture.angle();
        let neck = |pitch: f64| neck_ahead_of_body_centre(&self.setup.head, pitch);
        let odometry = robot_odometry(&sensors.body_odometry, neck(self.pitch.unwrap_or(pitch)), neck(pitch));
        self.pitch = Some(pitch);
        self.localizer.motion_update(&odometry);
        let _ = self.world.radial.motion_update(&odometry);
        for message in sensors.messages {
            self.hear(sensors.time, message);
        }
        if let Some(camera) = sensors.camera {
            self.perceive(sensors, camera);
        }
        let robot = self.localizer.estimate();
        let situation = Situation {
            time: sensors.time,
            identity: self.identity,
            game_state: sensors.game_state,
            penalised: sensors.penalised,
            robot: &robot,
            world: &self.world,
            teammates: &self.teammates,
            own_packet: self.last_sent.as_ref(),
            field: &self.setup.field,
            motion_state: sensors.motion_state,
        };
        let decision = self.behaviour.decide(&situation);
        let ball = self.world.ball.in_robot(&robot).zip(self.world.ball.last_seen());
        let head = self.setup.parameters.head.angles(
            sensors.time,
            decision.look,
            ball,
            self.setup.field.ball.radius(),
            &sensors.posture,
            &self.setup.head,
        );
        Actions {
            motion: self.kicks.request(decision.motion, sensors.motion_state),
            head,
            message: self.message_due(sensors.time, sensors.penalised),
        }
    }

    /// Vision (or the modelled percepts), then localization and the world model.
    fn perceive(&mut self, sensors: &Sensors, camera: CameraInput) {
        let percepts = match camera {
            CameraInput::Frame(image) => {
                let camera = CameraModel::new(&self.setup.head, &sensors.posture, &sensors.head);
                let (percepts, lines) = self.vision.see(image, &camera);
                self.world.radial.vision_update(lines, sensors.time);
                percepts
            }
            CameraInput::Percepts(percepts) => percepts.clone(),
        };
        self.localizer.sensor_update(&self.percept_landmarks.observations(&percepts));
        self.update_world(sensors.time, &percepts);
        self.last_percepts = Some(percepts);
    }

    fn update_world(&mut self, time: f64, percepts: &Percepts) {
        let robots: Vec<SeenRobot> = percepts
            .robots
            .iter()
            .map(|robot| SeenRobot {
                position_in_robot: robot.object.position_in_robot.xy(),
                teammate: robot.team == self.uniform,
            })
            .collect();
        let ball = percepts.ball.as_ref().map(|ball| ball.position_in_robot.xy());
        self.world.update(time, self.localizer.estimate(), ball, &robots);
    }

    /// Takes in bytes the radio received: a good packet of a teammate feeds the world model and
    /// what the behaviour knows of the team; anything else is counted by its reason and dropped.
    fn hear(&mut self, time: f64, bytes: &[u8]) {
        let packet = match decode(bytes, self.identity.team) {
            Ok(packet) if packet.player != self.identity.player => packet,
            Ok(_) => return,
            Err(rejection) => {
                self.rejected.count(&rejection);
                return;
            }
        };
        if packet.penalised {
            // Off the field: not an obstacle, and its ball is no evidence.
            self.world.teammates.forget(packet.player);
            self.teammates.heard(packet, time);
            return;
        }
        let report = TeammateReport { player: packet.player, robot_to_field: packet.robot_to_field, received_at: time };
        let ball = packet.ball.map(|ball| SharedBall {
            player: packet.player,
            position: ball.position,
            sees_ball: packet.sees_ball,
        });
        self.world.heard(time, report, ball);
        self.teammates.heard(packet, time);
    }

    /// The team packet's bytes, when one is due.
    fn message_due(&mut self, time: f64, penalised: bool) -> Option<Vec<u8>> {
        if time < self.next_message {
            return None;
        }
        self.next_message = time + self.setup.parameters.message_interval;
        self.sequence = self.sequence.wrapping_add(1);
        let robot = self.localizer.estimate();
        let last_seen = self.world.ball.last_seen();
        let ball = self.world.ball.belief().map(|belief| BallReport {
            position: belief.position,
            seen_ago: last_seen.map_or(f64::NAN, |seen| time - seen),
        });
        let sees_ball = !self.world.ball.is_lost(time, self.world.parameters())
            && last_seen.is_some_and(|seen| time - seen <= self.setup.parameters.message_interval);
        let packet = TeamPacket {
            team: self.identity.team,
            player: self.identity.player,
            sequence: self.sequence,
            sent_at: time,
            robot_to_field: robot.robot_to_field(),
            pose_uncertainty: PoseUncertainty {
                position_covariance: robot.position.covariance,
                heading_variance: robot.heading_variance,
            },
            ball,
            sees_ball,
            goalie: self.identity.goalie,
            penalised,
            role: self.behaviour.team_role(),
        };
        let bytes = encode(&packet).to_vec();
        self.last_sent = Some(packet);
        Some(bytes)
    }
}
