//! The body's planar velocity in its own frame, its limits and acceleration bound, and the
//! motion it produces over time.

use cmpack_geometry::frames::Body;
use cmpack_geometry::{Isometry2, sin_cos};
use serde::{Deserialize, Serialize};

use crate::walk_settings::WalkSettings;

/// Turn angles below this use the straight-line series of the constant-twist motion, radians.
const SMALL_TURN: f64 = 1e-6;

/// A velocity of the body in its own frame: forward (m/s), sideways to the left (m/s) and turn
/// (rad/s, counter-clockwise).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BodyVelocity {
    /// Forward speed, m/s.
    pub forward: f64,
    /// Speed to the left, m/s.
    pub sideways: f64,
    /// Turn rate, rad/s.
    pub turn: f64,
}

impl BodyVelocity {
    /// Standing still.
    pub const ZERO: BodyVelocity = BodyVelocity { forward: 0.0, sideways: 0.0, turn: 0.0 };

    /// A velocity from its three components.
    pub fn new(forward: f64, sideways: f64, turn: f64) -> Self {
        Self { forward, sideways, turn }
    }

    /// The request made feasible: non-finite components become zero, and a request outside the
    /// ellipsoid with the settings' maximum speeds as semi-axes is scaled back onto it.
    pub fn limited(self, settings: &WalkSettings) -> BodyVelocity {
        let finite = |value: f64| if value.is_finite() { value } else { 0.0 };
        let request = BodyVelocity::new(finite(self.forward), finite(self.sideways), finite(self.turn));
        let effort = ((request.forward / settings.max_forward_speed).powi(2)
            + (request.sideways / settings.max_sideways_speed).powi(2)
            + (request.turn / settings.max_turn_rate).powi(2))
        .sqrt();
        if effort > 1.0 { request.scaled(1.0 / effort) } else { request }
    }

    /// Every component multiplied by `factor`.
    pub fn scaled(self, factor: f64) -> BodyVelocity {
        BodyVelocity::new(self.forward * factor, self.sideways * factor, self.turn * factor)
    }

    /// The velocity `elapsed` seconds later when it moves towards `target` as fast as the
    /// acceleration bounds allow.
    pub fn approach(self, target: BodyVelocity, settings: &WalkSettings, elapsed: f64) -> BodyVelocity {
        let towards = |from: f64, to: f64, acceleration: f64| {
            let step = acceleration * elapsed;
            from + (to - from).clamp(-step, step)
        };
        BodyVelocity::new(
            towards(self.forward, target.forward, settings.forward_acceleration),
            towards(self.sideways, target.sideways, settings.sideways_acceleration),
            towards(self.turn, target.turn, settings.turn_acceleration),
        )
    }

    /// How long it takes to reach `target` as fast as the acceleration bounds allow, seconds.
    pub fn reaches(self, target: BodyVelocity, settings: &WalkSettings) -> f64 {
        let time =
            |from: f64, to: f64, acceleration: f64| if from == to { 0.0 } else { (to - from).abs() / acceleration };
        time(self.forward, target.forward, settings.forward_acceleration)
            .max(time(self.sideways, target.sideways, settings.sideways_acceleration))
            .max(time(self.turn, target.turn, settings.turn_acceleration))
    }

    /// Where the body ends up after moving at this constant velocity for `duration` seconds:
    /// its (level) frame at the end as a pose in its frame at the start.
    pub fn displacement(self, duration: f64) -> Isometry2<Body, Body> {
        let angle = self.turn * duration;
        let (along, across) = if angle.abs() < SMALL_TURN {
            (duration * (1.0 - angle * angle / 6.0), duration * angle / 2.0)
        } else {
            let (sin, cos) = sin_cos(angle);
            (sin / self.turn, (1.0 - cos) / self.turn)
        };
        Isometry2::new(
            self.forward * along - self.sideways * across,
            self.forward * across + self.sideways * along,
            angle,
        )
    }

    /// The body's expected motion from `start` to `end` seconds ahead of now, as the pose of its
    /// frame at `end` in its frame at `start`, when it now moves at `self` and accelerates
    /// towards `target` within the bounds.
    pub fn predicted_displacement(
        self,
        target: BodyVelocity,
        settings: &WalkSettings,
        start: f64,
        end: f64,
    ) -> Isometry2<Body, Body> {
        // Once the velocity has reached the target it stays there: the motion from then on is
        // one constant twist.
        if self.reaches(target, settings) <= start {
            return target.displacement(end - start);
        }
        let steps = settings.prediction_steps.max(1);
        let step = (end - start) / f64::from(steps);
        (0..steps).fold(Isometry2::identity(), |end_so_far_to_start, index| {
            let middle = start + (f64::from(index) + 0.5) * step;
            end_so_far_to_start * self.approach(target, settings, middle).displacement(step)
        })
    }

    /// The velocity, in the moving frame, of a point fixed on the ground at `point` (x, y) of
    /// that frame: the opposite of the body's motion there.
    pub fn ground_point_velocity(self, point: [f64; 2]) -> [f64; 2] {
        [-(self.forward - self.turn * point[1]), -(self.sideways + self.turn * point[0])]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn half_a_turn_at_constant_speed_ends_on_a_semicircle() {
        let velocity = BodyVelocity::new(0.1, 0.0, PI);
        let end = velocity.displacement(1.0);
        assert!(
            end.x().abs() < 1e-12 && (end.y() - 0.2 / PI).abs() < 1e-12 && (end.theta() - PI).abs() < 1e-12,
            "{end:?}"
        );
        let straight = BodyVelocity::new(0.1, 0.05, 0.0).displacement(2.0);
        assert!((straight.x() - 0.2).abs() < 1e-12 && (straight.y() - 0.1).abs() < 1e-12);
    }

    #[test]
    fn requests_are_limited_and_acceleration_is_bounded() {
        let settings = WalkSettings::default();
        let limited = BodyVelocity::new(1.0, 0.0, f64::NAN).limited(&settings);
        assert_eq!(limited, BodyVelocity::new(0.2, 0.0, 0.0));
        let after = BodyVelocity::ZERO.approach(limited, &settings, 0.1);
        assert!((after.forward - 0.05).abs() < 1e-12);
    }

    #[test]
    fn prediction_at_constant_velocity_matches_the_exact_motion() {
        let settings = WalkSettings::default();
        let velocity = BodyVelocity::new(0.15, -0.05, 1.0);
        let predicted = velocity.predicted_displacement(velocity, &settings, 0.2, 0.5);
        let exact = velocity.displacement(0.3);
        assert!((predicted.x() - exact.x()).abs() < 1e-12 && (predicted.y() - exact.y()).abs() < 1e-12);
    }

    #[test]
    fn the_time_to_reach_a_target_is_set_by_the_slowest_component() {
        let settings = WalkSettings::default();
        let target = BodyVelocity::new(0.1, -0.05, 0.6);
        assert!((BodyVelocity::ZERO.reaches(target, &settings) - 0.2).abs() < 1e-12);
        assert_eq!(target.reaches(target, &settings), 0.0);
    }

    #[test]
    fn prediction_while_accelerating_matches_a_fine_integration() {
        let settings = WalkSettings::default();
        let fine = WalkSettings { prediction_steps: 4000, ..settings };
        let (velocity, target) = (BodyVelocity::new(0.0, 0.02, 0.0), BodyVelocity::new(0.15, -0.05, 1.2));
        for (start, end) in [(0.0, 0.3), (0.1, 0.4), (0.25, 0.6)] {
            let predicted = velocity.predicted_displacement(target, &settings, start, end);
            let exact = velocity.predicted_displacement(target, &fine, start, end);
            let error = (predicted.origin() - exact.origin()).norm();
            let turned = (predicted.theta() - exact.theta()).abs();
            // The default four steps are within half a millimetre and a quarter of a degree of it.
            assert!(error < 5e-4 && turned < 4e-3, "{start}..{end}: {error} m, {turned} rad");
        }
    }

    #[test]
    fn a_ground_point_moves_backwards_and_against_the_turn() {
        let velocity = BodyVelocity::new(0.1, 0.0, 1.0);
        assert_eq!(velocity.ground_point_velocity([0.0, 0.1]), [0.0, 0.0]);
        assert_eq!(velocity.ground_point_velocity([0.1, 0.0]), [-0.1, -0.1]);
    }
}
