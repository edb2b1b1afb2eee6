//! A simulated ERS-210's body: the motion system (the motion state machine and its walk engine at
//! 8 ms frames) running what the robot's software asks, the body moving on the field by what the
//! walk achieves (its odometry, with slip), and the head joints where the software or a script
//! puts them.

use cmpack_agent::{Actions, neck_ahead_of_body_centre, robot_odometry};
use cmpack_aibo::{BodyPosture, CameraModel, Ers210Body, HeadAngles, Leg, PostureError};
use cmpack_field::Field;
use cmpack_geometry::frames::{Body, Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2};
use cmpack_motion::{
    BuiltinGait, GaitSet, IkError, MotionFrame, MotionSettings, MotionStateKind, MotionStateMachine, Strike,
    StrikingPart, WalkEngine, WalkParameters, WalkSettings,
};
use rand::Rng;

use crate::{SlippingBody, WalkSlip};

/// A kick's strike in this motion frame: where its striking parts are, and what it does to a ball
/// one of them meets.
#[derive(Debug, Clone, PartialEq)]
pub struct StrikeContact {
    /// The striking parts, on the ground in the robot frame.
    pub points_in_robot: Vec<Point2<Robot>>,
    /// The ball's direction after the strike, radians from the robot's heading.
    pub direction: f64,
    /// The ball's speed after the strike, m/s.
    pub speed: f64,
}

/// What one motion frame of a robot gave.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotStep {
    /// The motion system's frame.
    pub frame: MotionFrame,
    /// The strike, when a kick's moment of contact came in this frame.
    pub strike: Option<StrikeContact>,
    /// True when a trap's moment of closing came in this frame.
    pub catch: bool,
}

/// One robot's body on the field.
#[derive(Debug, Clone)]
pub struct SimulatedRobot {
    body: Ers210Body,
    motion: MotionStateMachine,
    slip: SlippingBody,
    robot_to_field: Isometry2<Robot, FieldFrame>,
    head: HeadAngles,
    head_request: HeadAngles,
    posture: BodyPosture,
    body_odometry: Isometry2<Body, Body>,
    script_time: Option<f64>,
}

impl SimulatedRobot {
    /// A robot standing at `robot_to_field`, walking the shipped trot (and large-rotation) gait.
    pub fn new(robot_to_field: Isometry2<Robot, FieldFrame>, slip: WalkSlip) -> Result<Self, IkError> {
        let body = Ers210Body::default();
        let gaits = GaitSet {
            normal: WalkParameters::builtin(BuiltinGait::Trot),
            large_rotation: WalkParameters::builtin(BuiltinGait::LargeRotation),
        };
        let engine = WalkEngine::new(&body.legs, gaits, WalkSettings::default())?;
        let standing = engine.standing_posture();
        let motion = MotionStateMachine::new(engine, MotionSettings::default())?;
        let posture = BodyPosture::new(standing.height, standing.pitch).unwrap_or_default();
        let head = HeadAngles::clamped(posture.angle(), 0.0, 0.0, &body.head);
        Ok(Self {
            body,
            motion,
            slip: SlippingBody::new(slip),
            robot_to_field,
            head,
            head_request: head,
            posture,
            body_odometry: Isometry2::identity(),
            script_time: None,
        })
    }

    /// The body's numbers.
    pub fn body(&self) -> &Ers210Body {
        &self.body
    }

    /// Where the robot truly is.
    pub fn robot_to_field(&self) -> Isometry2<Robot, FieldFrame> {
        self.robot_to_field
    }

    /// Puts the robot somewhere else (a referee's placement, a kidnap).
    pub fn place(&mut self, robot_to_field: Isometry2<Robot, FieldFrame>) {
        self.robot_to_field = robot_to_field;
    }

    /// How the body stands now.
    pub fn posture(&self) -> BodyPosture {
        self.posture
    }

    /// Where the head is now.
    pub fn head(&self) -> HeadAngles {
        self.head
    }

    /// What the motion system is doing.
    pub fn motion_state(&self) -> MotionStateKind {
        self.motion.state()
    }

    /// The body's level frame at the end of the last motion frame in that at its start.
    pub fn body_odometry(&self) -> Isometry2<Body, Body> {
        self.body_odometry
    }

    /// Takes the software's requests: the motion, and where the head should point.
    pub fn apply(&mut self, actions: &Actions) {
        self.motion.request(actions.motion.clone());
        self.head_request = actions.head;
    }

    /// One motion frame at `time`: the motion system steps, the body moves by what the walk
    /// achieved (slipping), but not through the walls (it stays where it was instead).
    pub fn step<R: Rng + ?Sized>(&mut self, time: f64, field: &Field, rng: &mut R) -> Result<RobotStep, PostureError> {
        let pitch_before = self.posture.angle();
        let frame = self.motion.step();
        let posture = BodyPosture::new(frame.posture.height, frame.posture.pitch)?;
        let neck = |pitch: f64| neck_ahead_of_body_centre(&self.body.head, pitch);
        let reported = robot_odometry(&frame.odometry, neck(pitch_before), neck(posture.angle()));
        let moved = self.robot_to_field * self.slip.achieved(time, &reported, rng);
        if field.contains(moved.x(), moved.y()) {
            self.robot_to_field = moved;
        }
        self.posture = posture;
        self.body_odometry = frame.odometry;
        self.head = match frame.head {
            Some(script) => HeadAngles::clamped(script.tilt, script.pan, script.roll, &self.body.head),
            None => self.head_request,
        };
        let before = self.script_time;
        self.script_time = self.motion.playing().map(|(_, into)| into);
        let came = |moment: f64| {
            before.is_none_or(|before| before < moment) && self.script_time.is_some_and(|into| into >= moment)
        };
        let script = self.motion.playing().map(|(script, _)| script);
        let catch = script.and_then(|script| script.catch()).is_some_and(|catch| came(catch.time));
        let strike = script.and_then(|script| script.strike()).filter(|strike| came(strike.time)).cloned();
        let strike = strike.map(|strike| self.contact(&strike, &frame));
        Ok(RobotStep { frame, strike, catch })
    }

    /// Where the striking parts of `strike` are in this frame, and what they do to the ball.
    fn contact(&self, strike: &Strike, frame: &MotionFrame) -> StrikeContact {
        let neck = neck_ahead_of_body_centre(&self.body.head, frame.posture.pitch);
        let kinematics = self.motion.engine().kinematics();
        let points_in_robot = strike
            .parts
            .iter()
            .map(|part| match part {
                StrikingPart::Paw(leg) => {
                    let index = Leg::ALL.iter().position(|known| known == leg).unwrap_or(0);
                    let paw = frame.posture.body_to_level(kinematics[index].paw_in_body(frame.leg_angles[index]));
                    Point2::new(paw.x - neck, paw.y)
                }
                StrikingPart::Head => {
                    CameraModel::new(&self.body.head, &self.posture, &self.head).position_in_robot().xy()
                }
            })
            .collect();
        StrikeContact { points_in_robot, direction: strike.direction, speed: strike.speed }
    }
}
