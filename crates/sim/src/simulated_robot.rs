//! A simulated ERS-210's body: the motion system (the motion state machine and its walk engine at
//! 8 ms frames) running what the robot's software asks, the body moving on the field by what the
//! walk achieves (its odometry, with slip), and the head joints where the software or a script
//! puts them.

use cmpack_agent::{Actions, neck_ahead_of_body_centre, robot_odometry};
use cmpack_aibo::{BodyPosture, Ers210Body, HeadAngles, PostureError};
use cmpack_field::Field;
use cmpack_geometry::Isometry2;
use cmpack_geometry::frames::{Body, Field as FieldFrame, Robot};
use cmpack_motion::{
    BuiltinGait, GaitSet, IkError, MotionFrame, MotionSettings, MotionStateKind, MotionStateMachine, WalkEngine,
    WalkParameters, WalkSettings,
};
use rand::Rng;

use crate::{SlippingBody, WalkSlip};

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
    pub fn step<R: Rng + ?Sized>(
        &mut self,
        time: f64,
        field: &Field,
        rng: &mut R,
    ) -> Result<MotionFrame, PostureError> {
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
        Ok(frame)
    }
}
