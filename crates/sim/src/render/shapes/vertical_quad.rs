//! A vertical rectangle standing on a segment of the ground: a wall, or a goal's wall; seen from both sides.

use cmpack_geometry::frames::Field;
use cmpack_geometry::{Point2, Point3, Vector2, Vector3};

use super::{ColumnRun, Hit, MIN_HIT_DISTANCE, PixelRay, facing};
use crate::render::pixel_rays::RowRays;
use crate::render::{ObjectId, Surface};

/// The least size of a ray direction's part along the quad's normal for the ray to meet it (below,
/// the ray runs along the quad's plane), in the direction's units.
const MIN_FACING: f64 = 1e-15;

/// The rectangle over the segment `start..end` (field frame) from height `bottom` to `top`.
#[derive(Debug, Clone, PartialEq)]
pub struct VerticalQuad {
    start: Point2<Field>,
    along: Vector2<Field>,
    length: f64,
    normal: Vector3<Field>,
    bottom: f64,
    top: f64,
    surface: Surface,
    object: ObjectId,
}

impl VerticalQuad {
    /// A quad over `start..end` (distinct points) between heights `bottom < top`.
    pub fn new(
        start: Point2<Field>,
        end: Point2<Field>,
        bottom: f64,
        top: f64,
        surface: Surface,
        object: ObjectId,
    ) -> Self {
        let span = end - start;
        let length = span.norm();
        let along = span / length;
        Self { start, along, length, normal: Vector3::new(-along.y, along.x, 0.0), bottom, top, surface, object }
    }

    /// The first hit along `ray` nearer than `max_distance`.
    #[inline]
    pub fn intersect(&self, ray: &PixelRay, max_distance: f64) -> Option<Hit> {
        let denominator = self.normal.x * ray.direction.x + self.normal.y * ray.direction.y;
        if denominator.abs() < MIN_FACING {
            return None;
        }
        let offset = Vector2::<Field>::new(self.start.x - ray.origin.x, self.start.y - ray.origin.y);
        let distance = (self.normal.x * offset.x + self.normal.y * offset.y) / denominator;
        if !(distance > MIN_HIT_DISTANCE && distance < max_distance) {
            return None;
        }
        let point = ray.at(distance);
        let position_along = self.along.dot(&Vector2::new(point.x - self.start.x, point.y - self.start.y));
        if !(0.0..=self.length).contains(&position_along) || !(self.bottom..=self.top).contains(&point.z) {
            return None;
        }
        Some(Hit { distance, normal: facing(self.normal, &ray.direction), surface: self.surface, object: self.object })
    }

    /// The hits of the rays of some columns of `rays`' row, each column given by its offset from
    /// the image centre (as [`RowRays::column_offset`] gives it) and the distance its nearest hit
    /// so far is at: `entries[i]` is the distance along column `i`'s ray where it meets the quad
    /// nearer than `nearest[i]` ([`Self::intersect`]'s, to the bit), or infinity, and `faces[i]`
    /// the side it is seen from (see [`Self::face_normal`]). Worked out for many columns at once,
    /// in vectors where the processor has AVX2 (the same bits without). All four lists are as long.
    pub fn entries(&self, rays: &RowRays, run: ColumnRun) {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2.
            return unsafe { self.entries_with_avx2(rays, run) };
        }
        self.entries_here(rays, run);
    }

    /// [`Self::entries`] compiled for AVX2 (without FMA, so that every sum rounds as it does
    /// without AVX2).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn entries_with_avx2(&self, rays: &RowRays, run: ColumnRun) {
        self.entries_here(rays, run);
    }

    /// [`Self::entries`], compiled for whatever the function it is inlined into may use:
    /// [`Self::intersect`]'s sums in its order, with its tests made by selection, so that the loop
    /// has no branch.
    #[inline(always)]
    fn entries_here(&self, rays: &RowRays, run: ColumnRun) {
        let count = run.column_offsets.len();
        let (column_offsets, nearest) = (run.column_offsets, &run.nearest[..count]);
        let (entries, faces) = (&mut run.entries[..count], &mut run.faces[..count]);
        let (centre, step) = rays.centre_and_step();
        let origin = rays.origin;
        let (normal, start, along) = (self.normal, self.start, self.along);
        let to_plane = normal.x * (start.x - origin.x) + normal.y * (start.y - origin.y);
        for i in 0..count {
            let offset = column_offsets[i];
            let direction = [centre.x + step.x * offset, centre.y + step.y * offset, centre.z + step.z * offset];
            let denominator = normal.x * direction[0] + normal.y * direction[1];
            let distance = to_plane / denominator;
            let point = [
                origin.x + direction[0] * distance,
                origin.y + direction[1] * distance,
                origin.z + direction[2] * distance,
            ];
            let position_along = along.x * (point[0] - start.x) + along.y * (point[1] - start.y);
            let hit = denominator.abs() >= MIN_FACING
                && distance > MIN_HIT_DISTANCE
                && distance < nearest[i]
                && position_along >= 0.0
                && position_along <= self.length
                && point[2] >= self.bottom
                && point[2] <= self.top;
            entries[i] = if hit { distance } else { f64::INFINITY };
            faces[i] = u8::from(denominator > 0.0);
        }
    }

    /// The normal, field frame, of the side [`Self::entries`] numbers `face`: 0 the side the
    /// quad's own normal points out of, 1 the other.
    pub fn face_normal(&self, face: u8) -> Vector3<Field> {
        if face == 1 { -self.normal } else { self.normal }
    }

    /// What the quad is made of.
    pub fn surface(&self) -> Surface {
        self.surface
    }

    /// The object the quad belongs to.
    pub fn object(&self) -> ObjectId {
        self.object
    }

    /// Its four corners as the corners of a flat box, in [`super::Bounds::corners`]' order (the
    /// start, then the end, twice at the bottom, then twice at the top).
    pub fn corners(&self) -> [Point3<Field>; 8] {
        let end = self.start + self.along * self.length;
        std::array::from_fn(|index| {
            let foot = if index & 1 == 0 { self.start } else { end };
            foot.with_z(if index & 4 == 0 { self.bottom } else { self.top })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_hits_the_quad_inside_and_misses_above_and_beside() {
        let quad = VerticalQuad::new(Point2::new(1.0, -1.0), Point2::new(1.0, 1.0), 0.0, 0.1, Surface::Wall, 7);
        let origin = Point3::new(0.0, 0.0, 0.05);
        let hit = quad.intersect(&PixelRay { origin, direction: Vector3::new(2.0, 0.0, 0.0) }, f64::INFINITY).unwrap();
        assert!((hit.distance - 0.5).abs() < 1e-12 && hit.object == 7);
        assert!((hit.normal - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
        assert!(quad.intersect(&PixelRay { origin, direction: Vector3::new(1.0, 0.0, 0.1) }, f64::INFINITY).is_none());
        assert!(quad.intersect(&PixelRay { origin, direction: Vector3::new(1.0, 1.5, 0.0) }, f64::INFINITY).is_none());
        assert!(quad.intersect(&PixelRay { origin, direction: Vector3::new(2.0, 0.0, 0.0) }, 0.4).is_none());
    }

    /// A row's entries, on every path this processor has, are [`VerticalQuad::intersect`]'s
    /// distances and normals to the bit, and infinity wherever it misses or is no nearer than
    /// what the column shows; walls and goal walls of every length and height, seen from both sides.
    #[test]
    fn a_rows_entries_are_the_ray_tests_to_the_bit() {
        use crate::render::shapes::row_views::row_near;
        use rand::RngExt;
        let mut rng = rand_pcg::Pcg64Mcg::new(8);
        let (mut hits, mut nearer_already, mut misses) = (0, 0, 0);
        for _ in 0..400 {
            let start = Point2::new(rng.random_range(-2.0..2.0), rng.random_range(-1.5..1.5));
            let heading = rng.random_range(-3.2..3.2f64);
            let length = rng.random_range(0.05..1.5);
            let end = start + Vector2::new(heading.cos(), heading.sin()) * length;
            let top = rng.random_range(0.05..0.3);
            let quad = VerticalQuad::new(start, end, 0.0, top, Surface::Wall, 7);
            let middle = Point3::new((start.x + end.x) / 2.0, (start.y + end.y) / 2.0, top / 2.0);
            let view = row_near(middle, &mut rng);
            let (rays, nearest) = (view.rays, &view.nearest);
            let width = nearest.len();
            let (mut entries, mut faces) = (vec![0.0; width], vec![0; width]);
            quad.entries(&rays, view.run(&mut entries, &mut faces));
            let dispatched = (entries.clone(), faces.clone());
            quad.entries_here(&rays, view.run(&mut entries, &mut faces));
            for (path, (entries, faces)) in [("dispatched", dispatched), ("portable", (entries, faces))] {
                for (x, &nearest) in nearest.iter().enumerate() {
                    match quad.intersect(&rays.ray(x as u32), nearest) {
                        Some(hit) => {
                            assert_eq!(entries[x].to_bits(), hit.distance.to_bits(), "{path} column {x}");
                            assert_eq!(quad.face_normal(faces[x]), hit.normal, "{path} column {x}");
                            hits += 1;
                        }
                        None => {
                            assert_eq!(entries[x], f64::INFINITY, "{path} column {x}");
                            let anywhere = quad.intersect(&rays.ray(x as u32), f64::INFINITY);
                            if anywhere.is_some() { nearer_already += 1 } else { misses += 1 }
                        }
                    }
                }
            }
        }
        assert!(hits > 5_000 && nearer_already > 1_000 && misses > 5_000, "{hits} {nearer_already} {misses}");
    }
}
