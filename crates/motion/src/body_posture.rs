//! Where the body is relative to the ground: its height and pitch, the frames they relate, and
//! the paws seen from the ground by forward kinematics.
//!
//! The level frame has its origin on the ground under the body centre, x along the body's
//! heading and z up; the body frame is the level frame raised by the height and pitched by
//! `R_y(pitch)`, so `point_in_level = (0, 0, height) + R_y(pitch) * point_in_body`.

use cmpack_geometry::frames::{Body, Ground};
use cmpack_geometry::{Isometry2, Point2, Point3};
use nalgebra::Vector3;

use crate::leg_angles::BodyLegAngles;
use crate::leg_kinematics::LegKinematics;

/// The body's height above the ground and its pitch.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyPosture {
    /// Height of the body centre above the ground, metres.
    pub height: f64,
    /// Pitch, radians, positive nose down.
    pub pitch: f64,
}

impl BodyPosture {
    /// A point of the level frame in the body frame.
    pub fn level_to_body(&self, point_in_level: Vector3<f64>) -> Vector3<f64> {
        let (sin, cos) = self.pitch.sin_cos();
        let raised = point_in_level - Vector3::new(0.0, 0.0, self.height);
        // R_y(-pitch) * raised.
        Vector3::new(raised.x * cos - raised.z * sin, raised.y, raised.x * sin + raised.z * cos)
    }

    /// A point of the body frame in the level frame.
    pub fn body_to_level(&self, point_in_body: Vector3<f64>) -> Vector3<f64> {
        let (sin, cos) = self.pitch.sin_cos();
        let p = point_in_body;
        Vector3::new(p.x * cos + p.z * sin, p.y, -p.x * sin + p.z * cos + self.height)
    }

    /// The posture that puts the lowest front paw and the lowest hind paw on the ground (paws
    /// in the body frame, ordered like `Leg::ALL`): how high and pitched a standing body is.
    pub fn resting_on(paws_in_body: &[Vector3<f64>; 4]) -> BodyPosture {
        let mut posture = BodyPosture::default();
        // Which paw is lowest depends on the pitch; two rounds settle it for leg-sized pitches.
        for _ in 0..2 {
            let height_in_level = |index: usize| posture.body_to_level(paws_in_body[index]).z;
            let lowest = |first: usize, second: usize| {
                if height_in_level(first) <= height_in_level(second) {
                    paws_in_body[first]
                } else {
                    paws_in_body[second]
                }
            };
            let (front, hind) = (lowest(0, 1), lowest(2, 3));
            let pitch = (front.z - hind.z).atan2(front.x - hind.x);
            let (sin, cos) = pitch.sin_cos();
            posture = BodyPosture { height: front.x * sin - front.z * cos, pitch };
        }
        posture
    }
}

/// The four paws in a ground frame, computed by forward kinematics from joint angles and the
/// body's pose (`body_to_ground`, of its level frame) and posture.
pub fn paws_in_ground(
    kinematics: &[LegKinematics; 4],
    angles: &BodyLegAngles,
    body_to_ground: Isometry2<Body, Ground>,
    posture: BodyPosture,
) -> [Point3<Ground>; 4] {
    std::array::from_fn(|index| {
        let in_level = posture.body_to_level(kinematics[index].paw_in_body(angles[index]));
        body_to_ground.transform(Point2::new(in_level.x, in_level.y)).with_z(in_level.z)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn level_and_body_frames_invert_each_other_and_nose_down_lowers_the_front() {
        let posture = BodyPosture { height: 0.1, pitch: 0.1 };
        let point = Vector3::new(0.05, 0.02, -0.08);
        assert!((posture.level_to_body(posture.body_to_level(point)) - point).norm() < 1e-12);
        assert!(posture.body_to_level(Vector3::new(0.1, 0.0, 0.0)).z < 0.1);
    }

    #[test]
    fn resting_on_puts_the_lowest_front_and_hind_paws_on_the_ground() {
        let posture = BodyPosture { height: 0.1, pitch: 0.08 };
        let in_level = [(0.065, 0.075, 0.0), (0.065, -0.075, 0.01), (-0.055, 0.075, 0.0), (-0.055, -0.075, 0.0)];
        let paws = in_level.map(|(x, y, z)| posture.level_to_body(Vector3::new(x, y, z)));
        let found = BodyPosture::resting_on(&paws);
        assert!((found.height - 0.1).abs() < 1e-12 && (found.pitch - 0.08).abs() < 1e-12, "{found:?}");
    }
}
