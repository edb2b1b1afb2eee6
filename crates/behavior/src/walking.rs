//! Walking to a place: the one way every behaviour here steers the walk.

use cmpack_geometry::frames::Robot;
use cmpack_geometry::{Point2, Vector2};
use cmpack_motion::BodyVelocity;

use crate::MotionIntent;

/// How a robot walks to a place (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Steering {
    /// Speed towards the place, m/s, ...
    pub speed: f64,
    /// ... slowing within this distance of it, metres.
    pub slow_within: f64,
    /// Turn rate per radian of heading error, rad/s per radian.
    pub turn_gain: f64,
}

impl Steering {
    /// Walks towards `target` (robot frame), turning by `facing` (radians, robot frame: the
    /// heading error to the way the robot should face).
    pub fn walk_to(&self, target: Point2<Robot>, facing: f64) -> MotionIntent {
        let offset = target.coords();
        let speed = self.speed * (offset.norm() / self.slow_within).min(1.0);
        let velocity = offset.try_normalize(1e-9).map_or(Vector2::zeros(), |direction| direction * speed);
        MotionIntent::Walk(BodyVelocity::new(velocity.x, velocity.y, self.turn_gain * facing))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn it_walks_at_full_speed_when_far_slows_near_and_turns_by_the_error() {
        let steering = Steering { speed: 0.2, slow_within: 0.4, turn_gain: 2.0 };
        let MotionIntent::Walk(far) = steering.walk_to(Point2::new(0.0, 2.0), 0.5) else { panic!("a walk") };
        assert!((far.sideways - 0.2).abs() < 1e-12 && far.forward.abs() < 1e-12 && (far.turn - 1.0).abs() < 1e-12);
        let MotionIntent::Walk(near) = steering.walk_to(Point2::new(0.1, 0.0), 0.0) else { panic!("a walk") };
        assert!((near.forward - 0.05).abs() < 1e-12, "{near:?}");
        let MotionIntent::Walk(there) = steering.walk_to(Point2::origin(), 0.0) else { panic!("a walk") };
        assert_eq!(there, BodyVelocity::new(0.0, 0.0, 0.0));
    }
}
