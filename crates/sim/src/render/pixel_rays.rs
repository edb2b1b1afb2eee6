//! The ray through every pixel centre of one view, in the field frame. The ray through `(u, v)` is
//! `R * (1, -(u - cu)/fx, -(v - cv)/fy)`: its direction is affine in the column along a row, so a
//! row is one start direction and one step per column.

use cmpack_aibo::CameraIntrinsics;
use cmpack_geometry::frames::{Camera, Field};
use cmpack_geometry::{Isometry3, Point3, Vector3};

use crate::render::shapes::PixelRay;

/// The per-view constants of the pixel rays.
#[derive(Debug, Clone, Copy)]
pub struct PixelRays {
    origin: Point3<Field>,
    through_centre: Vector3<Field>,
    per_column: Vector3<Field>,
    per_row: Vector3<Field>,
    centre_u: f64,
    centre_v: f64,
}

/// The rays of one image row.
#[derive(Debug, Clone, Copy)]
pub struct RowRays {
    /// The lens, field frame.
    pub origin: Point3<Field>,
    through_row_centre: Vector3<Field>,
    per_column: Vector3<Field>,
    centre_u: f64,
}

impl PixelRays {
    /// The rays of a camera with `intrinsics` at `camera_to_field`.
    pub fn new(camera_to_field: &Isometry3<Camera, Field>, intrinsics: &CameraIntrinsics) -> Self {
        Self {
            origin: camera_to_field.origin(),
            through_centre: camera_to_field.rotate(Vector3::x_axis()),
            per_column: camera_to_field.rotate(Vector3::new(0.0, -1.0 / intrinsics.fx, 0.0)),
            per_row: camera_to_field.rotate(Vector3::new(0.0, 0.0, -1.0 / intrinsics.fy)),
            centre_u: intrinsics.centre_u(),
            centre_v: intrinsics.centre_v(),
        }
    }

    /// The rays of row `y`.
    pub fn row(&self, y: u32) -> RowRays {
        RowRays {
            origin: self.origin,
            through_row_centre: self.through_centre + self.per_row * (f64::from(y) + 0.5 - self.centre_v),
            per_column: self.per_column,
            centre_u: self.centre_u,
        }
    }
}

impl RowRays {
    /// The (not unit) direction of the ray through the centre of column `x`.
    #[inline(always)]
    pub fn direction(&self, x: u32) -> Vector3<Field> {
        self.through_row_centre + self.per_column * (f64::from(x) + 0.5 - self.centre_u)
    }

    /// The ray through the centre of column `x`.
    #[inline(always)]
    pub fn ray(&self, x: u32) -> PixelRay {
        PixelRay { origin: self.origin, direction: self.direction(x) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_aibo::HeadGeometry;
    use cmpack_geometry::Point2;

    #[test]
    fn each_pixel_ray_is_the_camera_models_ray_through_the_pixel_centre() {
        let intrinsics = CameraIntrinsics::from_head(&HeadGeometry::default());
        let rotation = nalgebra::Rotation3::from_euler_angles(0.2, -0.4, 1.1);
        let camera_to_field = Isometry3::from_parts(Point3::new(0.3, -0.2, 0.25), rotation);
        let rays = PixelRays::new(&camera_to_field, &intrinsics);
        for (x, y) in [(0, 0), (87, 71), (175, 143), (20, 130)] {
            let centre = Point2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
            let expected = camera_to_field.rotate(intrinsics.direction_in_camera(&centre));
            let ray = rays.row(y).ray(x);
            assert!((ray.direction - expected).norm() < 1e-12, "({x}, {y})");
            assert!((ray.origin - camera_to_field.origin()).norm() < 1e-12);
        }
    }
}
