//! The horizon line in the image: where rays parallel to the ground plane come through.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Image;
use nalgebra::Rotation3;

use crate::CameraIntrinsics;

/// The image line `a*u + b*v + c = 0` of horizontal rays, scaled so that `a*u + b*v + c` is the
/// vertical component of the (unit-x, camera-frame) ray through `(u, v)`: positive above the horizon
/// (towards the sky), negative below (towards the ground).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HorizonLine {
    /// Coefficient of `u`.
    pub a: f64,
    /// Coefficient of `v`.
    pub b: f64,
    /// Constant term.
    pub c: f64,
}

impl HorizonLine {
    /// The horizon of a camera with these intrinsics and this camera-to-robot rotation.
    pub fn new(intrinsics: &CameraIntrinsics, camera_to_robot: &Rotation3<f64>) -> Self {
        let up = camera_to_robot.matrix().row(2);
        // up . (1, -(u - cu)/fx, -(v - cv)/fy)
        let a = -up[1] / intrinsics.fx;
        let b = -up[2] / intrinsics.fy;
        let c = up[0] + up[1] * intrinsics.centre_u() / intrinsics.fx + up[2] * intrinsics.centre_v() / intrinsics.fy;
        Self { a, b, c }
    }

    /// Positive above the horizon, negative below, zero on it.
    pub fn elevation(&self, image_point: &Point2<Image>) -> f64 {
        self.a * image_point.x + self.b * image_point.y + self.c
    }

    /// True when the ray through `image_point` rises above the ground plane's direction.
    pub fn is_above(&self, image_point: &Point2<Image>) -> bool {
        self.elevation(image_point) > 0.0
    }

    /// The image `v` of the horizon at column `u`, or `None` when the horizon is vertical in the image.
    pub fn v_at(&self, u: f64) -> Option<f64> {
        (self.b.abs() > 1e-12).then(|| -(self.a * u + self.c) / self.b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::HeadGeometry;
    use cmpack_geometry::{rotation_x, rotation_y};

    #[test]
    fn a_level_camera_has_the_horizon_through_the_centre_and_tilting_up_lowers_it() {
        let intrinsics = CameraIntrinsics::from_head(&HeadGeometry::default());
        let level = HorizonLine::new(&intrinsics, &Rotation3::identity());
        assert!((level.v_at(10.0).unwrap() - 72.0).abs() < 1e-9);
        assert!(level.is_above(&Point2::new(10.0, 10.0)));
        let up = HorizonLine::new(&intrinsics, &rotation_y(-0.2));
        let expected = 72.0 + intrinsics.fy * 0.2f64.tan();
        assert!((up.v_at(88.0).unwrap() - expected).abs() < 1e-9);
        let rolled = HorizonLine::new(&intrinsics, &rotation_x(0.3));
        assert!(rolled.v_at(0.0).unwrap() > rolled.v_at(176.0).unwrap());
    }
}
