//! One leg's state machine: down (the paw stays fixed on the ground while the body moves over
//! it) or in the air (the paw follows its air path to a set-down target refined every frame).

use cmpack_aibo::Leg;
use cmpack_geometry::frames::Body;
use cmpack_geometry::{Isometry2, Point2};
use nalgebra::Vector3;

use crate::air_path::AirPath;
use crate::foot_placement::{PlacementInputs, set_down_target};
use crate::walk_parameters::WalkParameters;

/// One frame's worth of what every leg's state machine needs.
#[derive(Debug, Clone, Copy)]
pub struct LegStepInputs<'a> {
    /// Simulation time at the end of the frame, seconds.
    pub time: f64,
    /// Walk phase at the start of the frame, in [0, 1).
    pub previous_phase: f64,
    /// Walk phase at the end of the frame, in [0, 1).
    pub phase: f64,
    /// The walk frame at the end of the frame, as a pose in the walk frame at its start.
    pub frame_motion: Isometry2<Body, Body>,
    /// The gait in force.
    pub parameters: &'a WalkParameters,
    /// The body's motion, for foot placement.
    pub placement: PlacementInputs<'a>,
}

/// A leg's state and its paw in the walk frame (origin on the ground under the body centre
/// without sway, x along the heading, z up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegCycle {
    leg: Leg,
    paw_in_walk: Vector3<f64>,
    air_path: Option<AirPath>,
}

impl LegCycle {
    /// A leg standing on its neutral point.
    pub fn standing(leg: Leg, parameters: &WalkParameters) -> Self {
        Self { leg, paw_in_walk: Vector3::from(parameters.leg(leg).neutral), air_path: None }
    }

    /// The paw in the walk frame, metres.
    pub fn paw_in_walk(&self) -> Vector3<f64> {
        self.paw_in_walk
    }

    /// True while the paw is in the air.
    pub fn in_air(&self) -> bool {
        self.air_path.is_some()
    }

    /// Advances the leg by one frame.
    pub fn step(&mut self, inputs: &LegStepInputs) {
        let leg_parameters = inputs.parameters.leg(self.leg);
        match self.air_path {
            None => {
                let ground_fixed =
                    inputs.frame_motion.inverse().transform(Point2::new(self.paw_in_walk.x, self.paw_in_walk.y));
                self.paw_in_walk = Vector3::new(ground_fixed.x, ground_fixed.y, self.paw_in_walk.z);
                if phase_crossed(inputs.previous_phase, inputs.phase, leg_parameters.lift_time) {
                    let [ground_x, ground_y] =
                        inputs.placement.velocity.ground_point_velocity([self.paw_in_walk.x, self.paw_in_walk.y]);
                    self.air_path = Some(AirPath::lift_off(
                        self.paw_in_walk,
                        Vector3::from(leg_parameters.lift_velocity) + Vector3::new(ground_x, ground_y, 0.0),
                        inputs.time,
                        inputs.parameters.air_fraction(self.leg) * inputs.parameters.period,
                        inputs.parameters.z_lift_bound(self.leg),
                    ));
                }
            }
            Some(ref mut path) => {
                let stance_duration = (1.0 - inputs.parameters.air_fraction(self.leg)) * inputs.parameters.period;
                let target = set_down_target(
                    leg_parameters,
                    &inputs.placement,
                    path.set_down_time() - inputs.time,
                    stance_duration,
                );
                self.paw_in_walk = path.advance(inputs.time, target, inputs.placement.settings.target_freeze_time);
                if path.is_down() {
                    self.air_path = None;
                }
            }
        }
    }
}

/// True when the phase passed `mark` during a frame from `previous` to `current` (phases in [0, 1),
/// wrapping at 1; `mark` counts as passed when the frame starts exactly on it).
pub fn phase_crossed(previous: f64, current: f64, mark: f64) -> bool {
    if current >= previous { previous <= mark && mark < current } else { mark >= previous || mark < current }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_handles_the_wrap_at_one() {
        assert!(phase_crossed(0.0, 0.02, 0.0));
        assert!(!phase_crossed(0.02, 0.04, 0.0));
        assert!(phase_crossed(0.99, 0.01, 0.0));
        assert!(phase_crossed(0.99, 0.01, 0.995));
        assert!(!phase_crossed(0.99, 0.01, 0.5));
    }
}
