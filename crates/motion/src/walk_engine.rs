//! The walk engine of the CMPack'02 report: a phase clock, four leg state machines, foot
//! placement from the body's expected motion, hop and sway, and the closed-form IK, producing a
//! frame every 8 ms.

use std::f64::consts::TAU;

use cmpack_aibo::{Leg, LegGeometry};
use cmpack_geometry::Isometry2;
use nalgebra::Vector3;

use crate::body_posture::BodyPosture;
use crate::body_velocity::BodyVelocity;
use crate::foot_placement::PlacementInputs;
use crate::gait_blend::{GaitBlend, GaitSet};
use crate::ik_error::IkError;
use crate::leg_angles::{BodyLegAngles, LegAngles};
use crate::leg_cycle::{LegCycle, LegStepInputs};
use crate::leg_kinematics::LegKinematics;
use crate::motion_frame::MotionFrame;
use crate::walk_parameters::WalkParameters;
use crate::walk_settings::WalkSettings;

/// The configuration the IK starts from when it solves the standing pose: upright limbs with a
/// bent knee, so that the nearest solution is the natural one.
const STANDING_GUESS: LegAngles = LegAngles { rotator: 0.0, shoulder: 0.1, knee: 0.5 };

/// The walk engine's state.
#[derive(Debug, Clone)]
pub struct WalkEngine {
    settings: WalkSettings,
    kinematics: [LegKinematics; 4],
    gaits: GaitSet,
    blend: GaitBlend,
    time: f64,
    phase: f64,
    velocity: BodyVelocity,
    request: BodyVelocity,
    legs: [LegCycle; 4],
    sway: f64,
    leg_angles: BodyLegAngles,
    still_since: Option<f64>,
}

impl WalkEngine {
    /// An engine standing on the normal gait's neutral points at time 0; an error when the
    /// standing pose is out of the legs' reach.
    pub fn new(geometry: &LegGeometry, gaits: GaitSet, settings: WalkSettings) -> Result<Self, IkError> {
        Self::standing(LegKinematics::all(geometry), gaits, settings, 0.0)
    }

    /// Stands again on the normal gait's neutral points, keeping the clock.
    pub fn restart(&mut self) {
        // The standing pose was reachable when the engine was made, and nothing it depends on changed.
        if let Ok(engine) = Self::standing(self.kinematics.clone(), self.gaits, self.settings, self.time) {
            *self = engine;
        }
    }

    fn standing(
        kinematics: [LegKinematics; 4],
        gaits: GaitSet,
        settings: WalkSettings,
        time: f64,
    ) -> Result<Self, IkError> {
        let leg_angles = standing_angles(&kinematics, &gaits.normal)?;
        Ok(Self {
            settings,
            kinematics,
            gaits,
            blend: GaitBlend::steady(gaits.normal, settings.parameter_blend_time),
            time,
            phase: 0.0,
            velocity: BodyVelocity::ZERO,
            request: BodyVelocity::ZERO,
            legs: Leg::ALL.map(|leg| LegCycle::standing(leg, &gaits.normal)),
            sway: 0.0,
            leg_angles,
            still_since: Some(time),
        })
    }

    /// Asks for a body velocity; it is limited to the settings' speeds and reached within the
    /// acceleration bounds.
    pub fn request(&mut self, velocity: BodyVelocity) {
        self.request = velocity.limited(&self.settings);
    }

    /// The (limited) velocity asked for.
    pub fn requested_velocity(&self) -> BodyVelocity {
        self.request
    }

    /// The body's velocity now.
    pub fn velocity(&self) -> BodyVelocity {
        self.velocity
    }

    /// The settings in force.
    pub fn settings(&self) -> &WalkSettings {
        &self.settings
    }

    /// The legs' models, ordered like `Leg::ALL`.
    pub fn kinematics(&self) -> &[LegKinematics; 4] {
        &self.kinematics
    }

    /// The parameters in force now.
    pub fn parameters(&self) -> WalkParameters {
        self.blend.current(self.time)
    }

    /// The joint angles of the last frame.
    pub fn leg_angles(&self) -> BodyLegAngles {
        self.leg_angles
    }

    /// The joint angles of the standing pose of the normal gait.
    pub fn standing_leg_angles(&self) -> Result<BodyLegAngles, IkError> {
        standing_angles(&self.kinematics, &self.gaits.normal)
    }

    /// The body posture of the standing pose.
    pub fn standing_posture(&self) -> BodyPosture {
        BodyPosture { height: self.gaits.normal.body_height, pitch: self.gaits.normal.body_angle }
    }

    /// True when the body has stood still, with nothing requested, for a whole cycle and every
    /// paw is down: the paws are back on their neutral points.
    pub fn is_settled(&self) -> bool {
        let period = self.parameters().period;
        self.still_since.is_some_and(|since| self.time - since >= period) && self.legs.iter().all(|leg| !leg.in_air())
    }

    /// Advances one frame.
    pub fn step(&mut self) -> MotionFrame {
        let settings = self.settings;
        let frame_period = settings.frame_period;
        let wanted = if self.request.turn.abs() > settings.large_rotation_turn_rate {
            self.gaits.large_rotation
        } else {
            self.gaits.normal
        };
        self.blend.switch_to(&wanted, self.time);
        self.velocity = self.velocity.approach(self.request, &settings, frame_period);
        let frame_motion = self.velocity.displacement(frame_period);
        self.time += frame_period;
        let parameters = self.blend.current(self.time);
        let previous_phase = self.phase;
        self.phase = (self.phase + frame_period / parameters.period).rem_euclid(1.0);
        let inputs = LegStepInputs {
            time: self.time,
            previous_phase,
            phase: self.phase,
            frame_motion,
            parameters: &parameters,
            placement: PlacementInputs { velocity: self.velocity, target_velocity: self.request, settings: &settings },
        };
        for leg in &mut self.legs {
            leg.step(&inputs);
        }
        let posture = BodyPosture {
            height: parameters.body_height + parameters.hop_amplitude * (2.0 * TAU * self.phase).sin(),
            pitch: parameters.body_angle,
        };
        let previous_sway = self.sway;
        self.sway = -parameters.sway_amplitude * (TAU * self.phase).sin();
        let mut unreachable = [None; 4];
        for (index, leg) in self.legs.iter().enumerate() {
            let paw_in_body = posture.level_to_body(leg.paw_in_walk() - Vector3::new(0.0, self.sway, 0.0));
            match self.kinematics[index].inverse(paw_in_body, self.leg_angles[index]) {
                Ok(angles) => self.leg_angles[index] = angles,
                Err(error) => unreachable[index] = Some(error),
            }
        }
        let is_still = self.velocity == BodyVelocity::ZERO && self.request == BodyVelocity::ZERO;
        self.still_since = if is_still { self.still_since.or(Some(self.time)) } else { None };
        MotionFrame {
            time: self.time,
            leg_angles: self.leg_angles,
            head: None,
            odometry: Isometry2::new(0.0, previous_sway, 0.0).inverse()
                * frame_motion
                * Isometry2::new(0.0, self.sway, 0.0),
            posture,
            legs_in_air: std::array::from_fn(|index| self.legs[index].in_air()),
            unreachable,
        }
    }
}

/// The joint angles that put every paw on its neutral point with the gait's body height and pitch.
fn standing_angles(kinematics: &[LegKinematics; 4], parameters: &WalkParameters) -> Result<BodyLegAngles, IkError> {
    let posture = BodyPosture { height: parameters.body_height, pitch: parameters.body_angle };
    let mut angles = [STANDING_GUESS; 4];
    for (index, leg) in Leg::ALL.into_iter().enumerate() {
        let paw_in_body = posture.level_to_body(Vector3::from(parameters.leg(leg).neutral));
        angles[index] = kinematics[index].inverse(paw_in_body, STANDING_GUESS)?;
    }
    Ok(angles)
}
