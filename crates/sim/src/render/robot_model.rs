//! The boxy robot the renderer draws for the other players: a body with a uniform band, a head and
//! four legs with uniform-coloured upper parts, sized like an ERS-210.

use cmpack_geometry::frames::{Field, Robot};
use cmpack_geometry::{Isometry2, Point3};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::render::shapes::OrientedBox;
use crate::render::{ObjectId, Surface};

/// The sizes of the drawn robot, metres, in its robot frame (origin on the ground under the neck).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RobotAppearance {
    /// Distance from the neck back to the body centre, along x.
    pub neck_ahead_of_body_centre: f64,
    /// Height of the body centre above the ground.
    pub body_centre_height: f64,
    /// Body box length, width and height.
    pub body_size: [f64; 3],
    /// Length of the uniform band round the middle of the body.
    pub uniform_band_length: f64,
    /// Head box length, width and height.
    pub head_size: [f64; 3],
    /// Head box centre above the neck base.
    pub head_centre_above_neck: f64,
    /// Head box centre ahead of the neck base.
    pub head_centre_ahead_of_neck: f64,
    /// Leg cross-section side.
    pub leg_thickness: f64,
    /// Distance along x of each shoulder from the body centre.
    pub shoulder_x: f64,
    /// Distance along y of each leg's centre line from the body's centre line.
    pub leg_y: f64,
    /// Length of the upper, uniform-coloured part of each leg.
    pub upper_leg_length: f64,
}

impl Default for RobotAppearance {
    fn default() -> Self {
        Self {
            neck_ahead_of_body_centre: 0.075,
            body_centre_height: 0.105,
            body_size: [0.19, 0.10, 0.08],
            uniform_band_length: 0.09,
            head_size: [0.08, 0.07, 0.07],
            head_centre_above_neck: 0.07,
            head_centre_ahead_of_neck: 0.03,
            leg_thickness: 0.03,
            shoulder_x: 0.0595,
            leg_y: 0.065,
            upper_leg_length: 0.064,
        }
    }
}

/// One box of the drawn robot, in its robot frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotPart {
    /// The box's centre, metres.
    pub centre: Point3<Robot>,
    /// Its length, width and height along the robot frame's axes, metres.
    pub size: [f64; 3],
    /// True for a uniform-coloured part, false for a grey one.
    pub uniform: bool,
}

impl RobotAppearance {
    /// The centre of the uniform band round the body, in the robot frame: the point of a robot that
    /// shows its team.
    pub fn uniform_centre(&self) -> Point3<Robot> {
        Point3::new(-self.neck_ahead_of_body_centre, 0.0, self.body_centre_height)
    }

    /// The robot's boxes in its own frame: the body (uniform band in the middle, grey ends), the
    /// head, and four legs with uniform-coloured upper parts.
    pub fn parts(&self) -> Vec<RobotPart> {
        let [length, width, height] = self.body_size;
        let centre = self.uniform_centre();
        let end_length = (length - self.uniform_band_length) / 2.0;
        let end_offset = self.uniform_band_length / 2.0 + end_length / 2.0;
        let part = |x: f64, y: f64, z: f64, size: [f64; 3], uniform: bool| RobotPart {
            centre: Point3::new(x, y, z),
            size,
            uniform,
        };
        let z = centre.z;
        let mut parts = vec![
            part(centre.x, 0.0, z, [self.uniform_band_length, width, height], true),
            part(centre.x + end_offset, 0.0, z, [end_length, width, height], false),
            part(centre.x - end_offset, 0.0, z, [end_length, width, height], false),
            part(self.head_centre_ahead_of_neck, 0.0, z + self.head_centre_above_neck, self.head_size, false),
        ];
        let knee = z - self.upper_leg_length;
        let side = self.leg_thickness;
        for x in [centre.x + self.shoulder_x, centre.x - self.shoulder_x] {
            for y in [self.leg_y, -self.leg_y] {
                parts.push(part(x, y, (z + knee) / 2.0, [side, side, z - knee], true));
                parts.push(part(x, y, knee / 2.0, [side, side, knee], false));
            }
        }
        parts
    }

    /// The robot's boxes in the field frame: grey parts with `body_object`, uniform parts (of `uniform`)
    /// with `uniform_object`.
    pub fn boxes(
        &self,
        robot_to_field: &Isometry2<Robot, Field>,
        uniform: Surface,
        body_object: ObjectId,
        uniform_object: ObjectId,
    ) -> Vec<OrientedBox> {
        self.parts()
            .into_iter()
            .map(|part| {
                let (surface, object) =
                    if part.uniform { (uniform, uniform_object) } else { (Surface::RobotBody, body_object) };
                let centre = robot_to_field.transform(part.centre.xy());
                let half_size = Vector3::from(part.size) / 2.0;
                OrientedBox::new(centre.with_z(part.centre.z), robot_to_field.theta(), half_size, surface, object)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::shapes::PixelRay;

    #[test]
    fn the_robot_stands_on_the_ground_with_its_uniform_band_in_the_middle() {
        let boxes = RobotAppearance::default().boxes(&Isometry2::new(1.0, 0.0, 0.0), Surface::Red, 10, 11);
        assert_eq!(boxes.len(), 12);
        let lowest = boxes.iter().flat_map(|part| part.corners()).map(|corner| corner.z).fold(f64::INFINITY, f64::min);
        assert!(lowest.abs() < 1e-12);
        let nearest = |ray: &PixelRay| {
            boxes
                .iter()
                .filter_map(|part| part.intersect(ray, f64::INFINITY))
                .min_by(|a, b| a.distance.total_cmp(&b.distance))
        };
        let side_ray =
            PixelRay { origin: Point3::new(0.925, 1.0, 0.105), direction: -cmpack_geometry::Vector3::y_axis() };
        let hit = nearest(&side_ray).unwrap();
        assert_eq!((hit.surface, hit.object), (Surface::Red, 11));
        let over_ray =
            PixelRay { origin: Point3::new(0.925, 1.0, 0.30), direction: -cmpack_geometry::Vector3::y_axis() };
        assert!(nearest(&over_ray).is_none());
    }
}
