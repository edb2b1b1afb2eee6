//! A vertical rectangle standing on a segment of the ground: a wall, or a goal's wall; seen from both sides.

use cmpack_geometry::frames::Field;
use cmpack_geometry::{Point2, Point3, Vector2, Vector3};

use super::{Hit, MIN_HIT_DISTANCE, PixelRay, facing};
use crate::render::{ObjectId, Surface};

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
        if denominator.abs() < 1e-15 {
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
}
