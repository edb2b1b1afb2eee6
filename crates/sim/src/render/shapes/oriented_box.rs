//! A box turned about the vertical: a part of a robot.

use cmpack_geometry::frames::Field;
use cmpack_geometry::{Point3, Vector3};

use super::{Hit, MIN_HIT_DISTANCE, PixelRay};
use crate::render::pixel_rays::RowRays;
use crate::render::{ObjectId, Surface};

/// A box with its centre in the field frame, turned by `heading` about z, with half-sizes along its own axes.
#[derive(Debug, Clone, PartialEq)]
pub struct OrientedBox {
    centre: Point3<Field>,
    cos_heading: f64,
    sin_heading: f64,
    half_size: nalgebra::Vector3<f64>,
    surface: Surface,
    object: ObjectId,
}

impl OrientedBox {
    /// A box around `centre` with its x axis at `heading` (radians, counter-clockwise) and these half-sizes.
    pub fn new(
        centre: Point3<Field>,
        heading: f64,
        half_size: nalgebra::Vector3<f64>,
        surface: Surface,
        object: ObjectId,
    ) -> Self {
        let (sin_heading, cos_heading) = heading.sin_cos();
        Self { centre, cos_heading, sin_heading, half_size, surface, object }
    }

    /// A field-frame vector along the box's own axes (which have no frame tag of their own).
    fn to_local(&self, vector: &Vector3<Field>) -> nalgebra::Vector3<f64> {
        nalgebra::Vector3::new(
            self.cos_heading * vector.x + self.sin_heading * vector.y,
            -self.sin_heading * vector.x + self.cos_heading * vector.y,
            vector.z,
        )
    }

    fn to_field(&self, vector: &nalgebra::Vector3<f64>) -> Vector3<Field> {
        Vector3::new(
            self.cos_heading * vector.x - self.sin_heading * vector.y,
            self.sin_heading * vector.x + self.cos_heading * vector.y,
            vector.z,
        )
    }

    /// The first hit along `ray` nearer than `max_distance`, from outside.
    #[inline]
    pub fn intersect(&self, ray: &PixelRay, max_distance: f64) -> Option<Hit> {
        let origin = self.to_local(&(ray.origin - self.centre));
        let direction = self.to_local(&ray.direction);
        let (distance, axis) = slab_entry(&origin, &direction, &self.half_size, max_distance)?;
        let mut normal_local = nalgebra::Vector3::zeros();
        normal_local[axis] = -direction[axis].signum();
        Some(Hit { distance, normal: self.to_field(&normal_local), surface: self.surface, object: self.object })
    }

    /// The box seen along one image row: its test of each column's ray with the parts that are
    /// the same along the row (the lens in the box's axes, the row's rays turned into them) done once.
    pub fn along_row(&self, rays: &RowRays) -> BoxAlongRow<'_> {
        let (centre, step) = rays.centre_and_step();
        BoxAlongRow {
            part: self,
            origin: self.to_local(&(rays.origin - self.centre)),
            through_centre: self.to_local(&centre),
            per_column: self.to_local(&step),
        }
    }

    /// Its eight corners, in [`super::Bounds::corners`]' order along its own axes.
    pub fn corners(&self) -> [Point3<Field>; 8] {
        std::array::from_fn(|index| {
            let side = |bit: usize| if index & (1 << bit) == 0 { -1.0 } else { 1.0 };
            let offset = self.half_size.component_mul(&nalgebra::Vector3::new(side(0), side(1), side(2)));
            self.centre + self.to_field(&offset)
        })
    }
}

/// An [`OrientedBox`] and one image row's rays, in the box's own axes.
#[derive(Debug, Clone, Copy)]
pub struct BoxAlongRow<'a> {
    part: &'a OrientedBox,
    origin: nalgebra::Vector3<f64>,
    through_centre: nalgebra::Vector3<f64>,
    per_column: nalgebra::Vector3<f64>,
}

impl BoxAlongRow<'_> {
    /// The first hit, nearer than `max_distance`, of the ray `column_offset` columns right of the
    /// image centre (as [`RowRays::column_offset`] gives it); the same as the box's own test of
    /// that ray but for rounding.
    #[inline]
    pub fn intersect(&self, column_offset: f64, max_distance: f64) -> Option<Hit> {
        let direction = self.through_centre + self.per_column * column_offset;
        let (distance, axis) = slab_entry(&self.origin, &direction, &self.part.half_size, max_distance)?;
        let mut normal_local = nalgebra::Vector3::zeros();
        normal_local[axis] = -direction[axis].signum();
        Some(Hit {
            distance,
            normal: self.part.to_field(&normal_local),
            surface: self.part.surface,
            object: self.part.object,
        })
    }
}

/// Where the line `origin + s * direction` enters the box of `half_size` centred on the origin of
/// its own axes (all three given along those axes), if it does at an `s` between
/// [`MIN_HIT_DISTANCE`] and `max_distance`: that `s` and the axis of the face it enters through.
/// The slab test: the line is inside the box from the last of its entries into the three slabs
/// between opposite faces to the first of its exits, and it enters through a face of the slab it
/// entered last; a line parallel to a slab has infinite entry and exit distances, on the side that
/// says whether it runs inside. Which face of a slab comes first is picked by the direction's sign,
/// and the largest and least by plain comparisons, so that none of it branches.
#[inline]
pub fn slab_entry(
    origin: &nalgebra::Vector3<f64>,
    direction: &nalgebra::Vector3<f64>,
    half_size: &nalgebra::Vector3<f64>,
    max_distance: f64,
) -> Option<(f64, usize)> {
    let slab = |axis: usize| {
        let (o, half, inverse) = (origin[axis], half_size[axis], 1.0 / direction[axis]);
        let (low, high) = ((-half - o) * inverse, (half - o) * inverse);
        if inverse < 0.0 { (high, low) } else { (low, high) }
    };
    let larger = |a: f64, b: f64| if a > b { a } else { b };
    let smaller = |a: f64, b: f64| if a < b { a } else { b };
    let ((near_x, far_x), (near_y, far_y), (near_z, far_z)) = (slab(0), slab(1), slab(2));
    let entry = larger(larger(near_x, near_y), near_z);
    let exit = smaller(smaller(far_x, far_y), far_z);
    if !(entry <= exit && entry > MIN_HIT_DISTANCE && entry < max_distance) {
        return None;
    }
    let axis = if entry == near_x {
        0
    } else if entry == near_y {
        1
    } else {
        2
    };
    Some((entry, axis))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_4;

    #[test]
    fn a_turned_box_is_hit_on_its_corner_side_and_its_corners_are_turned_too() {
        let cube =
            OrientedBox::new(Point3::new(2.0, 0.0, 0.5), FRAC_PI_4, nalgebra::Vector3::repeat(0.5), Surface::Red, 9);
        let ray = PixelRay { origin: Point3::new(0.0, 0.0, 0.5), direction: Vector3::x_axis() };
        let hit = cube.intersect(&ray, f64::INFINITY).unwrap();
        assert!((hit.distance - (2.0 - 0.5 * 2f64.sqrt())).abs() < 1e-9);
        assert!(hit.normal.x < 0.0 && hit.normal.z == 0.0);
        let farthest = cube.corners().iter().map(|corner| corner.x).fold(f64::NEG_INFINITY, f64::max);
        assert!((farthest - (2.0 + 0.5 * 2f64.sqrt())).abs() < 1e-9);
        let above = PixelRay { origin: Point3::new(0.0, 0.0, 1.1), direction: Vector3::x_axis() };
        assert!(cube.intersect(&above, f64::INFINITY).is_none());
        let down = PixelRay { origin: Point3::new(2.0, 0.0, 3.0), direction: -Vector3::z_axis() };
        assert_eq!(cube.intersect(&down, f64::INFINITY).unwrap().normal, Vector3::z_axis());
    }
}
