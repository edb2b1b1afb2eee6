//! A box turned about the vertical: a part of a robot.

use cmpack_geometry::frames::Field;
use cmpack_geometry::{Point3, Vector3};

use super::{ColumnRun, Hit, MIN_HIT_DISTANCE, PixelRay};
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
    /// The entries into the box of the rays of some columns of the row the box was seen along,
    /// each column given by its offset from the image centre (as [`RowRays::column_offset`] gives
    /// it) and the distance its nearest hit so far is at: `entries[i]` is the distance along
    /// column `i`'s ray where it enters the box nearer than `nearest[i]` (the scalar
    /// [`slab_entry`] to the bit), or infinity, and `faces[i]` the face it enters through (see
    /// [`Self::face_normal`]). Worked out for many columns at once, in vectors where the processor
    /// has AVX2 (the same bits without). All four lists are as long.
    pub fn entries(&self, run: ColumnRun) {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2.
            return unsafe { self.entries_with_avx2(run) };
        }
        self.entries_here(run);
    }

    /// [`Self::entries`] compiled for AVX2 (without FMA, so that every sum rounds as it does
    /// without AVX2).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn entries_with_avx2(&self, run: ColumnRun) {
        self.entries_here(run);
    }

    /// [`Self::entries`], compiled for whatever the function it is inlined into may use: the slab
    /// test of [`slab_entry`] with every choice made by selection, so that the loop has no branch.
    #[inline(always)]
    fn entries_here(&self, run: ColumnRun) {
        let count = run.column_offsets.len();
        let (column_offsets, nearest) = (run.column_offsets, &run.nearest[..count]);
        let (entries, faces) = (&mut run.entries[..count], &mut run.faces[..count]);
        let half = [self.part.half_size.x, self.part.half_size.y, self.part.half_size.z];
        let origin = [self.origin.x, self.origin.y, self.origin.z];
        let centre = [self.through_centre.x, self.through_centre.y, self.through_centre.z];
        let step = [self.per_column.x, self.per_column.y, self.per_column.z];
        let larger = |a: f64, b: f64| if a > b { a } else { b };
        let smaller = |a: f64, b: f64| if a < b { a } else { b };
        for i in 0..count {
            let offset = column_offsets[i];
            let slab = |axis: usize| {
                let direction = centre[axis] + step[axis] * offset;
                let inverse = 1.0 / direction;
                let (low, high) = ((-half[axis] - origin[axis]) * inverse, (half[axis] - origin[axis]) * inverse);
                let (near, far) = if inverse < 0.0 { (high, low) } else { (low, high) };
                // The face on the positive side is met when the ray runs towards negative values.
                let against = u8::from(direction.is_sign_negative());
                (near, far, against)
            };
            let ((near_x, far_x, against_x), (near_y, far_y, against_y), (near_z, far_z, against_z)) =
                (slab(0), slab(1), slab(2));
            let entry = larger(larger(near_x, near_y), near_z);
            let exit = smaller(smaller(far_x, far_y), far_z);
            let hit = entry <= exit && entry > MIN_HIT_DISTANCE && entry < nearest[i];
            entries[i] = if hit { entry } else { f64::INFINITY };
            faces[i] = if entry == near_x {
                against_x
            } else if entry == near_y {
                2 + against_y
            } else {
                4 + against_z
            };
        }
    }

    /// The outward normal, field frame, of face `face` as [`Self::entries`] numbers them: twice
    /// the axis, plus one for the face on the axis' positive side.
    pub fn face_normal(&self, face: u8) -> Vector3<Field> {
        let mut normal_local = nalgebra::Vector3::zeros();
        normal_local[usize::from(face / 2)] = if face % 2 == 1 { 1.0 } else { -1.0 };
        self.part.to_field(&normal_local)
    }

    /// What the box is made of.
    pub fn surface(&self) -> Surface {
        self.part.surface
    }

    /// The object the box belongs to.
    pub fn object(&self) -> ObjectId {
        self.part.object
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

    /// A row's entries, on every path this processor has, are the scalar slab test's distances
    /// and normals to the bit, and infinity wherever that test misses or is no nearer than what
    /// the column shows; they agree with the box's own ray test but for rounding. Boxes of every
    /// size and heading, seen from near and far by cameras aimed roughly at them.
    #[test]
    fn a_rows_entries_are_the_slab_tests_to_the_bit() {
        use crate::render::shapes::row_views::row_near;
        use rand::RngExt;
        let mut rng = rand_pcg::Pcg64Mcg::new(5);
        let (mut hits, mut nearer_already, mut misses) = (0, 0, 0);
        for _ in 0..400 {
            let half = nalgebra::Vector3::from_fn(|_, _| rng.random_range(0.005..0.15));
            let centre = Point3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), half.z);
            let part = OrientedBox::new(centre, rng.random_range(-3.2..3.2), half, Surface::Red, 4);
            let view = row_near(centre, &mut rng);
            let (rays, nearest) = (view.rays, &view.nearest);
            let width = nearest.len();
            let along = part.along_row(&rays);
            let (mut entries, mut faces) = (vec![0.0; width], vec![0; width]);
            along.entries(view.run(&mut entries, &mut faces));
            let dispatched = (entries.clone(), faces.clone());
            along.entries_here(view.run(&mut entries, &mut faces));
            for (path, (entries, faces)) in [("dispatched", dispatched), ("portable", (entries, faces))] {
                for (x, &nearest) in nearest.iter().enumerate() {
                    let direction = along.through_centre + along.per_column * rays.column_offset(x as u32);
                    let own = part.intersect(&rays.ray(x as u32), f64::INFINITY);
                    match slab_entry(&along.origin, &direction, &part.half_size, nearest) {
                        Some((distance, axis)) => {
                            let mut normal = nalgebra::Vector3::zeros();
                            normal[axis] = -direction[axis].signum();
                            assert_eq!(entries[x].to_bits(), distance.to_bits(), "{path} column {x}");
                            assert_eq!(along.face_normal(faces[x]), part.to_field(&normal), "{path} column {x}");
                            let own = own.expect("the box's own test hits too").distance;
                            assert!((own - distance).abs() <= 1e-9 * distance, "{path} column {x}");
                            hits += 1;
                        }
                        None => {
                            assert_eq!(entries[x], f64::INFINITY, "{path} column {x}");
                            if own.is_some() { nearer_already += 1 } else { misses += 1 }
                        }
                    }
                }
            }
        }
        assert!(hits > 5_000 && nearer_already > 1_000 && misses > 5_000, "{hits} {nearer_already} {misses}");
    }
}
