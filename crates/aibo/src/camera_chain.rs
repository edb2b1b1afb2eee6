//! The kinematic model of the head (the design's section 3): where the camera is in the robot frame
//! for a body posture and head angles, and the geometry that follows from it.

use cmpack_geometry::frames::{Camera, Image, Robot};
use cmpack_geometry::{Isometry3, Point2, Point3, Vector2, Vector3, rotation_x, rotation_y, rotation_z};

use crate::{BodyPosture, CameraIntrinsics, HeadAngles, HeadGeometry, HorizonLine, Ray};

/// The camera pose in the robot frame (origin on the ground under the neck, +x forward, +y left,
/// z up) and its intrinsics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraModel {
    /// Maps camera-frame points to robot-frame points; its rotation's columns are the camera axes.
    pub camera_to_robot: Isometry3<Camera, Robot>,
    /// The pinhole intrinsics.
    pub intrinsics: CameraIntrinsics,
}

/// The camera pose in the robot frame: the neck at `(0, 0, n.z)` with
/// `n = (0, 0, h) + R_y(p) * body_centre_to_neck`, head orientation `R_y(p) R_y(-t) R_z(q) R_x(r)`,
/// lens at `neck + R_head * neck_to_camera`.
pub fn camera_to_robot(head: &HeadGeometry, posture: &BodyPosture, angles: &HeadAngles) -> Isometry3<Camera, Robot> {
    let body_pitch = rotation_y(posture.angle());
    let neck_under_body_centre = nalgebra::Vector3::new(0.0, 0.0, posture.height())
        + body_pitch * nalgebra::Vector3::from(head.body_centre_to_neck);
    let neck_in_robot = Point3::new(0.0, 0.0, neck_under_body_centre.z);
    let head_to_robot = body_pitch * rotation_y(-angles.tilt()) * rotation_z(angles.pan()) * rotation_x(angles.roll());
    let neck_to_camera_in_robot = Vector3::wrap(head_to_robot * nalgebra::Vector3::from(head.neck_to_camera));
    Isometry3::from_parts(neck_in_robot + neck_to_camera_in_robot, head_to_robot)
}

impl CameraModel {
    /// The camera of `head` for this posture and these head angles.
    pub fn new(head: &HeadGeometry, posture: &BodyPosture, angles: &HeadAngles) -> Self {
        Self { camera_to_robot: camera_to_robot(head, posture, angles), intrinsics: CameraIntrinsics::from_head(head) }
    }

    /// The lens position in the robot frame, metres.
    pub fn position_in_robot(&self) -> Point3<Robot> {
        self.camera_to_robot.origin()
    }

    /// Continuous image coordinates of a robot-frame point, or `None` when it is behind the lens.
    /// Pixel `(x, y)` covers `[x, x+1) x [y, y+1)`.
    pub fn project(&self, point_in_robot: &Point3<Robot>) -> Option<Point2<Image>> {
        self.intrinsics.project(&self.camera_to_robot.inverse_transform(*point_in_robot))
    }

    /// The ray from the lens through continuous image point `(u, v)`, in the robot frame.
    pub fn ray_through(&self, image_point: &Point2<Image>) -> Ray<Robot> {
        let direction_in_robot = self.camera_to_robot.rotate(self.intrinsics.direction_in_camera(image_point));
        Ray { origin: self.position_in_robot(), direction: direction_in_robot.normalize() }
    }

    /// Where the ray through `image_point` meets the ground plane raised to `height`, if it does in front of the lens.
    pub fn point_on_plane(&self, image_point: &Point2<Image>, height: f64) -> Option<Point3<Robot>> {
        self.ray_through(image_point).intersect_horizontal_plane(height)
    }

    /// The horizon: the image line of the rays parallel to the ground.
    pub fn horizon(&self) -> HorizonLine {
        HorizonLine::new(&self.intrinsics, self.camera_to_robot.rotation())
    }

    /// The unit image-space direction in which a point seen at `image_point` moves when it moves along
    /// the robot's -z axis (straight down), whatever its distance; `None` at the vanishing point of
    /// vertical lines, where there is no direction.
    pub fn image_down_direction(&self, image_point: &Point2<Image>) -> Option<Vector2<Image>> {
        let down_in_camera = self.camera_to_robot.inverse_rotate(-Vector3::z_axis());
        let intrinsics = &self.intrinsics;
        // d/ds of the projection of P + s * down, times xc (> 0): the same for every P on the ray.
        let direction = Vector2::new(
            -intrinsics.fx * down_in_camera.y - (image_point.x - intrinsics.centre_u()) * down_in_camera.x,
            -intrinsics.fy * down_in_camera.z - (image_point.y - intrinsics.centre_v()) * down_in_camera.x,
        );
        let length = direction.norm();
        (length > 1e-12).then(|| direction / length)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    fn camera(tilt: f64, pan: f64, roll: f64) -> CameraModel {
        let head = HeadGeometry::default();
        let posture = BodyPosture::default();
        CameraModel::new(&head, &posture, &HeadAngles::new(tilt, pan, roll, &head).unwrap())
    }

    #[test]
    fn with_a_level_body_and_head_the_lens_is_where_the_offsets_add_up() {
        let head = HeadGeometry::default();
        let posture = BodyPosture::new(0.1, 0.0).unwrap();
        let model = CameraModel::new(&head, &posture, &HeadAngles::new(0.0, 0.0, 0.0, &head).unwrap());
        assert_relative_eq!(
            model.position_in_robot().inner,
            nalgebra::Point3::new(0.0666, 0.0, 0.1 + 0.050 + 0.048),
            epsilon = 1e-12
        );
        let centre = model.project(&Point3::new(2.0, 0.0, model.position_in_robot().z)).unwrap();
        assert_relative_eq!(centre.inner, nalgebra::Point2::new(88.0, 72.0), epsilon = 1e-9);
    }

    #[test]
    fn a_nose_down_body_with_equal_tilt_looks_level_and_panning_left_moves_points_right() {
        let model = camera(BodyPosture::default().angle(), 0.0, 0.0);
        let forward = model.camera_to_robot.rotate(Vector3::x_axis());
        assert_relative_eq!(forward.inner, nalgebra::Vector3::x(), epsilon = 1e-12);
        let panned = camera(BodyPosture::default().angle(), 0.5, 0.0);
        let ahead = Point3::new(3.0, 0.0, 0.1);
        assert!(panned.project(&ahead).unwrap().x > model.project(&ahead).unwrap().x);
    }

    #[test]
    fn looking_down_the_ray_meets_the_ground_in_front() {
        let model = camera(-0.6, 0.2, 0.0);
        let point = model.point_on_plane(&Point2::new(88.0, 72.0), 0.0).unwrap();
        assert!(point.x > 0.0 && point.y > 0.0 && point.z.abs() < 1e-12);
        assert!(model.point_on_plane(&Point2::new(88.0, 0.0), 1.0).is_none());
    }

    #[test]
    fn the_down_direction_points_down_the_image_for_a_level_camera_and_matches_a_finite_difference() {
        let level = camera(BodyPosture::default().angle(), 0.0, 0.0);
        assert_relative_eq!(
            level.image_down_direction(&Point2::new(30.0, 40.0)).unwrap().inner,
            nalgebra::Vector2::new(0.0, 1.0),
            epsilon = 1e-9
        );
        let model = camera(-0.3, 0.7, 0.4);
        let pixel = Point2::new(20.5, 100.5);
        for distance in [0.3, 2.0] {
            let point = model.ray_through(&pixel).at(distance);
            let lowered = model.project(&(point - Vector3::z_axis() * 1e-6)).unwrap();
            let expected = (lowered - model.project(&point).unwrap()).normalize();
            assert_relative_eq!(model.image_down_direction(&pixel).unwrap().inner, expected.inner, epsilon = 1e-5);
        }
    }

    proptest! {
        #[test]
        fn projecting_a_point_on_the_ray_through_a_pixel_gives_that_pixel_back(
            tilt in -1.4f64..0.75, pan in -1.5f64..1.5, roll in -0.5f64..0.5,
            u in 0.0f64..176.0, v in 0.0f64..144.0, distance in 0.05f64..10.0,
        ) {
            let model = camera(tilt, pan, roll);
            let pixel = Point2::new(u, v);
            let ray = model.ray_through(&pixel);
            prop_assert!((ray.direction.norm() - 1.0).abs() < 1e-12);
            let back = model.project(&ray.at(distance)).unwrap();
            prop_assert!((back - pixel).norm() < 1e-7, "{back} vs {pixel}");
        }

        #[test]
        fn the_ray_through_a_projected_point_passes_through_that_point(
            tilt in -1.4f64..0.75, pan in -1.5f64..1.5, roll in -0.5f64..0.5,
            x in -3.0f64..3.0, y in -3.0f64..3.0, z in 0.0f64..0.5,
        ) {
            let model = camera(tilt, pan, roll);
            let point = Point3::new(x, y, z);
            if let Some(pixel) = model.project(&point) {
                let ray = model.ray_through(&pixel);
                let along = (point - ray.origin).dot(&ray.direction);
                prop_assert!(along > 0.0);
                prop_assert!((ray.at(along) - point).norm() < 1e-9 * (1.0 + along));
            }
        }
    }
}
