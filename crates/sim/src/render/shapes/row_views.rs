//! Drawn image rows for the shapes' tests: a camera near a point, aimed roughly at it, one row
//! through or near where the point is seen, and what each column shows already.

use cmpack_aibo::{CameraIntrinsics, HeadGeometry};
use cmpack_geometry::frames::Field;
use cmpack_geometry::{Isometry3, Point3};
use rand::{Rng, RngExt};

use crate::render::pixel_rays::{PixelRays, RowRays};
use crate::render::shapes::ColumnRun;

/// One drawn row.
pub struct RowView {
    /// The row's rays.
    pub rays: RowRays,
    /// Each column's offset from the image centre.
    pub column_offsets: Vec<f64>,
    /// What each column shows already: a third something at a drawn distance (some nearer than
    /// the shape, some farther), the rest nothing.
    pub nearest: Vec<f64>,
}

/// A row of a camera between 0.1 and 2 m from `target` at the height of an AIBO's head, aimed at
/// it give or take a few tenths of a radian and rolled, through or within 8 rows of `target`.
pub fn row_near(target: Point3<Field>, rng: &mut impl Rng) -> RowView {
    let intrinsics = CameraIntrinsics::from_head(&HeadGeometry::default());
    let (range, bearing) = (rng.random_range(0.1..2.0), rng.random_range(-3.2..3.2f64));
    let lens =
        Point3::new(target.x - range * bearing.cos(), target.y - range * bearing.sin(), rng.random_range(0.05..0.35));
    let pitch = (lens.z - target.z).atan2(range) + rng.random_range(-0.2..0.2);
    let yaw = bearing + rng.random_range(-0.3..0.3);
    let rotation = nalgebra::Rotation3::from_euler_angles(rng.random_range(-0.5..0.5), pitch, yaw);
    let camera_to_field = Isometry3::from_parts(lens, rotation);
    let seen_at = intrinsics.project(&camera_to_field.inverse_transform(target));
    let row = seen_at.map_or(72.0, |point| point.y) + rng.random_range(-8.0..8.0);
    let row = row.clamp(0.0, f64::from(intrinsics.height - 1)) as u32;
    let rays = PixelRays::new(&camera_to_field, &intrinsics).row(row);
    let column_offsets = (0..intrinsics.width).map(|x| rays.column_offset(x)).collect();
    let nearest = (0..intrinsics.width)
        .map(|_| match rng.next_u32() % 3 {
            0 => rng.random_range(0.05..2.5),
            _ => f64::INFINITY,
        })
        .collect();
    RowView { rays, column_offsets, nearest }
}

impl RowView {
    /// The row's columns for a shape's test, with `entries` and `faces` (as long as the row) for its answers.
    pub fn run<'a>(&'a self, entries: &'a mut [f64], faces: &'a mut [u8]) -> ColumnRun<'a> {
        ColumnRun { column_offsets: &self.column_offsets, nearest: &self.nearest, entries, faces }
    }
}
