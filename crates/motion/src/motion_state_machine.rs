//! The motion state machine: stand, walk, play a script (kicks, get-up). Behaviour asks for a
//! state; the machine gets there by smooth transitions: a walk first comes to rest on its neutral
//! points, poses change by joint-space eases, and a script always finishes before anything else.

use std::sync::Arc;

use cmpack_geometry::Isometry2;

use crate::body_posture::BodyPosture;
use crate::body_velocity::BodyVelocity;
use crate::hermite::smooth_step;
use crate::ik_error::IkError;
use crate::leg_angles::BodyLegAngles;
use crate::motion_frame::{HeadAngles, MotionFrame};
use crate::motion_script::MotionScript;
use crate::motion_settings::MotionSettings;
use crate::walk_engine::WalkEngine;

/// What behaviour asks motion for.
#[derive(Debug, Clone, PartialEq)]
pub enum MotionRequest {
    /// Stand still on the walk's neutral points.
    Stand,
    /// Walk at this velocity.
    Walk(BodyVelocity),
    /// Play a script once; the request is used up when the script starts (then the machine stands
    /// unless asked for something else).
    Play(Arc<MotionScript>),
}

/// Which state the machine is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionStateKind {
    /// Standing still.
    Standing,
    /// Walking (including coming to rest).
    Walking,
    /// Easing from one pose to another.
    Transition,
    /// Playing a script.
    Playing,
}

/// Where a transition leads.
#[derive(Debug, Clone, PartialEq)]
enum AfterTransition {
    Stand,
    Play(Arc<MotionScript>),
}

/// An ease from one pose to another.
#[derive(Debug, Clone, PartialEq)]
struct Transition {
    from: (BodyLegAngles, HeadAngles),
    to: (BodyLegAngles, HeadAngles),
    started: f64,
    duration: f64,
    then: AfterTransition,
}

#[derive(Debug, Clone, PartialEq)]
enum State {
    Standing,
    Walking,
    Transition(Box<Transition>),
    Playing { script: Arc<MotionScript>, started: f64 },
}

/// The state machine, owning the walk engine.
#[derive(Debug, Clone)]
pub struct MotionStateMachine {
    settings: MotionSettings,
    engine: WalkEngine,
    state: State,
    request: MotionRequest,
    time: f64,
    leg_angles: BodyLegAngles,
    head: Option<HeadAngles>,
    standing: BodyLegAngles,
}

impl MotionStateMachine {
    /// A machine standing in the engine's standing pose at time 0.
    pub fn new(engine: WalkEngine, settings: MotionSettings) -> Result<Self, IkError> {
        let standing = engine.standing_leg_angles()?;
        Ok(Self {
            settings,
            engine,
            state: State::Standing,
            request: MotionRequest::Stand,
            time: 0.0,
            leg_angles: standing,
            head: None,
            standing,
        })
    }

    /// Asks for a state; it replaces any earlier request not yet acted on.
    pub fn request(&mut self, request: MotionRequest) {
        self.request = request;
    }

    /// The state now.
    pub fn state(&self) -> MotionStateKind {
        match self.state {
            State::Standing => MotionStateKind::Standing,
            State::Walking => MotionStateKind::Walking,
            State::Transition(_) => MotionStateKind::Transition,
            State::Playing { .. } => MotionStateKind::Playing,
        }
    }

    /// The script being played and how far into it it is, seconds (`None` when none is playing).
    pub fn playing(&self) -> Option<(&MotionScript, f64)> {
        match &self.state {
            State::Playing { script, started } => Some((script.as_ref(), self.time - started)),
            _ => None,
        }
    }

    /// The walk engine (for its settings and leg models).
    pub fn engine(&self) -> &WalkEngine {
        &self.engine
    }

    /// Advances one frame.
    pub fn step(&mut self) -> MotionFrame {
        self.act_on_request();
        let frame_period = self.engine.settings().frame_period;
        if self.state == State::Walking {
            let mut frame = self.engine.step();
            self.time += frame_period;
            frame.time = self.time;
            self.leg_angles = frame.leg_angles;
            self.head = None;
            if !matches!(self.request, MotionRequest::Walk(_)) && self.engine.is_settled() {
                self.begin_transition(self.standing, None, AfterTransition::Stand);
            }
            return frame;
        }
        self.time += frame_period;
        match self.state.clone() {
            State::Standing | State::Walking => {}
            State::Transition(transition) => {
                let Transition { from, to, started, duration, then } = *transition;
                let ease = smooth_step((self.time - started) / duration);
                self.leg_angles = std::array::from_fn(|leg| from.0[leg].lerp(to.0[leg], ease));
                self.head = Some(from.1.lerp(to.1, ease));
                if self.time >= started + duration {
                    self.state = match then {
                        AfterTransition::Stand => {
                            self.head = None;
                            State::Standing
                        }
                        AfterTransition::Play(script) => State::Playing { script, started: self.time },
                    };
                }
            }
            State::Playing { script, started } => {
                let keyframe = script.sample(self.time - started);
                self.leg_angles = keyframe.leg_angles;
                self.head = Some(keyframe.head);
                if self.time - started >= script.duration() {
                    self.begin_transition(self.standing, Some(keyframe.head), AfterTransition::Stand);
                }
            }
        }
        self.still_frame()
    }

    /// Starts what the request asks for where the state allows it.
    fn act_on_request(&mut self) {
        match (&self.state, self.request.clone()) {
            (State::Standing, MotionRequest::Walk(velocity)) => {
                self.engine.restart();
                self.engine.request(velocity);
                self.state = State::Walking;
            }
            (State::Standing, MotionRequest::Play(script)) => {
                let first = script.keyframes()[0];
                self.request = MotionRequest::Stand;
                self.begin_transition(first.leg_angles, Some(first.head), AfterTransition::Play(script));
            }
            (State::Walking, MotionRequest::Walk(velocity)) => self.engine.request(velocity),
            (State::Walking, _) => self.engine.request(BodyVelocity::ZERO),
            _ => {}
        }
    }

    /// Eases from the current pose to `to` (head from its last commanded angles, or straight ahead,
    /// to `to_head`, or straight ahead). After a script the head stays where its end put it.
    fn begin_transition(&mut self, to: BodyLegAngles, to_head: Option<HeadAngles>, then: AfterTransition) {
        let from_head = self.head.unwrap_or_default();
        let to_head = to_head.unwrap_or_default();
        let largest_change = (0..4)
            .flat_map(|leg| {
                let (before, after) = (self.leg_angles[leg].to_array(), to[leg].to_array());
                (0..3).map(move |joint| (after[joint] - before[joint]).abs())
            })
            .chain([
                (to_head.tilt - from_head.tilt).abs(),
                (to_head.pan - from_head.pan).abs(),
                (to_head.roll - from_head.roll).abs(),
            ])
            .fold(0.0, f64::max);
        // A rest-to-rest ease peaks at 1.5 times its mean speed.
        let duration =
            (1.5 * largest_change / self.settings.transition_joint_rate).max(self.settings.transition_min_time);
        self.state = State::Transition(Box::new(Transition {
            from: (self.leg_angles, from_head),
            to: (to, to_head),
            started: self.time,
            duration,
            then,
        }));
    }

    /// The frame of a body that is not walking: no odometry, posture and contacts from the legs.
    fn still_frame(&self) -> MotionFrame {
        let kinematics = self.engine.kinematics();
        let paws_in_body = std::array::from_fn(|leg| kinematics[leg].paw_in_body(self.leg_angles[leg]));
        let posture = BodyPosture::resting_on(&paws_in_body);
        MotionFrame {
            time: self.time,
            leg_angles: self.leg_angles,
            head: self.head,
            odometry: Isometry2::identity(),
            posture,
            legs_in_air: paws_in_body.map(|paw| posture.body_to_level(paw).z > self.settings.contact_height),
            unreachable: [None; 4],
        }
    }
}
