//! A sphere: the ball.

use cmpack_geometry::frames::Field;
use cmpack_geometry::{Point3, Vector3};

use super::{Bounds, Hit, MIN_HIT_DISTANCE, PixelRay};
use crate::render::{ObjectId, Surface};

/// A sphere in the field frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Sphere {
    centre: Point3<Field>,
    radius: f64,
    surface: Surface,
    object: ObjectId,
}

impl Sphere {
    /// A sphere of `radius` around `centre`.
    pub fn new(centre: Point3<Field>, radius: f64, surface: Surface, object: ObjectId) -> Self {
        Self { centre, radius, surface, object }
    }

    /// The first hit along `ray` nearer than `max_distance`, from outside.
    #[inline]
    pub fn intersect(&self, ray: &PixelRay, max_distance: f64) -> Option<Hit> {
        let to_origin = ray.origin - self.centre;
        let a = ray.direction.norm_squared();
        let half_b = to_origin.dot(&ray.direction);
        let c = to_origin.norm_squared() - self.radius * self.radius;
        let discriminant = half_b * half_b - a * c;
        if discriminant < 0.0 {
            return None;
        }
        let distance = (-half_b - discriminant.sqrt()) / a;
        if !(distance > MIN_HIT_DISTANCE && distance < max_distance) {
            return None;
        }
        let normal = (ray.at(distance) - self.centre) / self.radius;
        Some(Hit { distance, normal, surface: self.surface, object: self.object })
    }

    /// The box around the sphere.
    pub fn bounds(&self) -> Bounds {
        let half = Vector3::new(self.radius, self.radius, self.radius);
        Bounds { min: self.centre - half, max: self.centre + half }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_near_side_is_hit_with_an_outward_normal() {
        let sphere = Sphere::new(Point3::new(1.0, 0.0, 0.0), 0.5, Surface::Orange, 3);
        let ray = PixelRay { origin: Point3::origin(), direction: Vector3::x_axis() };
        let hit = sphere.intersect(&ray, f64::INFINITY).unwrap();
        assert!((hit.distance - 0.5).abs() < 1e-12);
        assert!((hit.normal + Vector3::x_axis()).norm() < 1e-12);
        let above = PixelRay { origin: Point3::new(0.0, 0.0, 0.6), direction: Vector3::x_axis() };
        assert!(sphere.intersect(&above, f64::INFINITY).is_none());
    }
}
