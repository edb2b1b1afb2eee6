//! Where a paw in the air should set down: at the point from which, staying fixed on the ground
//! while the body moves on as expected, it passes its neutral point at the set phase of its stance.

use cmpack_geometry::Point2;
use nalgebra::Vector3;

use crate::body_velocity::BodyVelocity;
use crate::walk_parameters::LegWalkParameters;
use crate::walk_settings::WalkSettings;

/// What foot placement needs to know about the body and the gait.
#[derive(Debug, Clone, Copy)]
pub struct PlacementInputs<'a> {
    /// The body's velocity now.
    pub velocity: BodyVelocity,
    /// The (limited) velocity it accelerates towards.
    pub target_velocity: BodyVelocity,
    /// The acceleration bounds, the neutral phase and the prediction steps.
    pub settings: &'a WalkSettings,
}

/// A set-down point and the paw's velocity there, both in the walk frame of the set-down moment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SetDownTarget {
    /// Where the paw touches the ground, metres.
    pub position: Vector3<f64>,
    /// Its velocity as it arrives (the set-down velocity relative to the ground), m/s.
    pub velocity: Vector3<f64>,
}

/// The target of a leg that sets down `time_to_set_down` seconds from now and then stays on the
/// ground for `stance_duration` seconds.
pub fn set_down_target(
    leg: &LegWalkParameters,
    inputs: &PlacementInputs,
    time_to_set_down: f64,
    stance_duration: f64,
) -> SetDownTarget {
    let set_down = time_to_set_down.max(0.0);
    let at_neutral = set_down + inputs.settings.neutral_stance_fraction * stance_duration;
    let set_down_to_neutral =
        inputs.velocity.predicted_displacement(inputs.target_velocity, inputs.settings, set_down, at_neutral);
    let [neutral_x, neutral_y, neutral_z] = leg.neutral;
    let planar = set_down_to_neutral.transform(Point2::new(neutral_x, neutral_y));
    let velocity_at_set_down = inputs.velocity.approach(inputs.target_velocity, inputs.settings, set_down);
    let [ground_x, ground_y] = velocity_at_set_down.ground_point_velocity([planar.x, planar.y]);
    SetDownTarget {
        position: Vector3::new(planar.x, planar.y, neutral_z),
        velocity: Vector3::from(leg.set_down_velocity) + Vector3::new(ground_x, ground_y, 0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::walk_parameters::{BuiltinGait, WalkParameters};

    #[test]
    fn walking_forward_places_the_paw_ahead_of_neutral_by_the_distance_to_mid_stance() {
        let settings = WalkSettings::default();
        let leg = WalkParameters::builtin(BuiltinGait::Trot).lf;
        let velocity = BodyVelocity::new(0.2, 0.0, 0.0);
        let inputs = PlacementInputs { velocity, target_velocity: velocity, settings: &settings };
        let target = set_down_target(&leg, &inputs, 0.1, 0.22);
        assert!((target.position.x - (leg.neutral[0] + 0.2 * 0.11)).abs() < 1e-12, "{target:?}");
        assert!((target.velocity.x + 0.2).abs() < 1e-12 && target.velocity.z < 0.0);
    }

    #[test]
    fn standing_still_places_the_paw_on_its_neutral_point() {
        let settings = WalkSettings::default();
        let leg = WalkParameters::builtin(BuiltinGait::Trot).rh;
        let still = BodyVelocity::ZERO;
        let inputs = PlacementInputs { velocity: still, target_velocity: still, settings: &settings };
        assert_eq!(set_down_target(&leg, &inputs, 0.05, 0.22).position, Vector3::from(leg.neutral));
    }
}
