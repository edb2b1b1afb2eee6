//! The ray through every pixel centre of one view, in the field frame. The ray through `(u, v)` is
//! `R * (1, -(u - cu)/fx, -(v - cv)/fy)`: its direction is affine in the column along a row, so a
//! row is one start direction and one step per column, and the ground points a row sees lie on a
//! line in the field, reached by a projective map of the column.

use std::ops::Range;

use cmpack_aibo::CameraIntrinsics;
use cmpack_geometry::frames::{Camera, Field};
use cmpack_geometry::{Isometry3, Point3, Vector2, Vector3};

use crate::render::shapes::PixelRay;

/// The share of a reach given up to rounding when a run of ground pixels is measured.
const REACH_MARGIN: f64 = 1e-6;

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
    /// `w = c d_z - d c_z` (horizontal parts) for the step `c` per column and the direction `d` of
    /// any column: the same for every column of the row.
    ground_spread: Vector2<Field>,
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
        let (d, c) = (self.through_centre + self.per_row * (f64::from(y) + 0.5 - self.centre_v), self.per_column);
        RowRays {
            origin: self.origin,
            through_row_centre: d,
            per_column: c,
            centre_u: self.centre_u,
            ground_spread: Vector2::new(c.x * d.z - d.x * c.z, c.y * d.z - d.y * c.z),
        }
    }
}

impl RowRays {
    /// The (not unit) direction of the ray through the centre of column `x`.
    #[inline(always)]
    pub fn direction(&self, x: u32) -> Vector3<Field> {
        self.through_row_centre + self.per_column * self.column_offset(x)
    }

    /// The direction through the row's centre and the step per column, with the column's offset
    /// from the centre as [`Self::column_offset`] gives it: `direction(x) = centre + step * offset(x)`.
    pub fn centre_and_step(&self) -> (Vector3<Field>, Vector3<Field>) {
        (self.through_row_centre, self.per_column)
    }

    /// The column of the image centre (the principal point), in pixels from the left edge.
    pub fn centre_u(&self) -> f64 {
        self.centre_u
    }

    /// How many columns pixel `x`'s centre is right of the image centre.
    #[inline(always)]
    pub fn column_offset(&self, x: u32) -> f64 {
        f64::from(x) + 0.5 - self.centre_u
    }

    /// The ray through the centre of column `x`.
    #[inline(always)]
    pub fn ray(&self, x: u32) -> PixelRay {
        PixelRay { origin: self.origin, direction: self.direction(x) }
    }

    /// The columns below `width` whose rays fall towards the ground: one range (maybe empty),
    /// since a ray's upward component changes monotonically along the row.
    pub fn falling_columns(&self, width: u32) -> Range<u32> {
        let falls = |x: u32| self.direction(x).z < 0.0;
        // The first column where `test` holds, for a `test` that holds from some column on.
        let first_where = |test: &dyn Fn(u32) -> bool| {
            let (mut low, mut high) = (0, width);
            while low < high {
                let middle = (low + high) / 2;
                if test(middle) { high = middle } else { low = middle + 1 }
            }
            low
        };
        if width > 0 && falls(0) { 0..first_where(&|x| !falls(x)) } else { first_where(&falls)..width }
    }

    /// The unit field-frame direction in which the row's ground points move as the column grows.
    pub fn ground_direction(&self) -> Vector2<Field> {
        -self.ground_spread.normalize()
    }

    /// How many columns from `x` on (at least 1, and not beyond `end`) see ground points nearer
    /// than `reach` to the ground point that column `x` sees (which must be ground).
    ///
    /// With `d` the direction at `x` and `c` the step per column, the ground point `k` columns on
    /// is `o - o_z (d + k c) / (d_z + k c_z)`, which is `o_z k |w| / (d_z (d_z + k c_z))` away from
    /// column `x`'s, along `-w`; while the rays fall, both `d_z` and `d_z + k c_z` are negative, so
    /// the distance stays below `reach` exactly while `k (o_z |w| - reach d_z c_z) < reach d_z^2`.
    pub fn ground_run(&self, x: u32, reach: f64, end: u32) -> u32 {
        let (d_z, c_z) = (self.direction(x).z, self.per_column.z);
        let reach = reach * (1.0 - REACH_MARGIN);
        let growth = self.origin.z * self.ground_spread.norm() - reach * d_z * c_z;
        let further = if growth > 0.0 { reach * d_z * d_z / growth } else { f64::INFINITY };
        // The casts truncate and saturate: an unbounded run ends at `end`.
        1 + (further as u32).min(end - x - 1)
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

    #[test]
    fn the_falling_columns_are_those_whose_rays_fall() {
        let intrinsics = CameraIntrinsics::from_head(&HeadGeometry::default());
        for roll in [-0.6, -0.1, 0.0, 0.3] {
            let rotation = nalgebra::Rotation3::from_euler_angles(roll, 0.05, 0.4);
            let rays = PixelRays::new(&Isometry3::from_parts(Point3::new(0.0, 0.0, 0.2), rotation), &intrinsics);
            for y in 0..intrinsics.height {
                let row = rays.row(y);
                let falling = row.falling_columns(intrinsics.width);
                for x in 0..intrinsics.width {
                    assert_eq!(falling.contains(&x), row.direction(x).z < 0.0, "roll {roll}, ({x}, {y})");
                }
            }
        }
    }

    #[test]
    fn a_ground_run_holds_the_columns_whose_ground_points_are_within_the_reach_and_no_more() {
        let intrinsics = CameraIntrinsics::from_head(&HeadGeometry::default());
        let rotation = nalgebra::Rotation3::from_euler_angles(0.1, 0.45, 0.7);
        let camera_to_field = Isometry3::from_parts(Point3::new(0.3, -0.2, 0.25), rotation);
        let rays = PixelRays::new(&camera_to_field, &intrinsics);
        let ground_point = |row: &RowRays, x: u32| {
            let ray = row.ray(x);
            ray.at(-ray.origin.z / ray.direction.z)
        };
        let mut runs = 0;
        for y in [60, 100, 143] {
            let row = rays.row(y);
            for (x, reach) in [(0, 0.05), (40, 0.3), (100, 0.01), (170, 1.0)] {
                assert!(row.direction(x).z < 0.0);
                let run = row.ground_run(x, reach, intrinsics.width);
                let start = ground_point(&row, x);
                for inside in x..x + run {
                    assert!((ground_point(&row, inside) - start).norm() < reach, "row {y}, {x}..{inside}");
                }
                let next = x + run;
                if next < intrinsics.width && row.direction(next).z < 0.0 {
                    assert!((ground_point(&row, next) - start).norm() >= reach * (1.0 - 2.0 * REACH_MARGIN));
                }
                let step = (ground_point(&row, x + 1) - start).xy();
                assert!((step.normalize() - row.ground_direction()).norm() < 1e-9, "row {y}");
                runs += usize::from(run > 1);
            }
        }
        assert!(runs >= 6, "{runs} runs longer than a pixel");
    }
}
