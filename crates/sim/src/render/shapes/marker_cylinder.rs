//! A marker: an upright cylinder standing on the ground, a white base with two colour bands above it.

use cmpack_geometry::frames::Field;
use cmpack_geometry::{Point2, Point3, Vector3};

use super::{Bounds, Hit, MIN_HIT_DISTANCE, PixelRay};
use crate::render::{ObjectId, Surface};

/// One section of a marker's height: where it starts, and what it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarkerSection {
    /// Height where the section begins, metres.
    pub from_height: f64,
    /// Its surface.
    pub surface: Surface,
    /// Its object.
    pub object: ObjectId,
}

/// The cylinder of `radius` around the vertical axis through `axis`, from the ground to `top`, in
/// three sections from the bottom up: base, lower band, upper band. Its flat top is a part of the upper band.
#[derive(Debug, Clone, PartialEq)]
pub struct MarkerCylinder {
    axis: Point2<Field>,
    radius: f64,
    top: f64,
    sections: [MarkerSection; 3],
}

impl MarkerCylinder {
    /// A marker; `sections` are base, lower band, upper band, with increasing `from_height` below `top`.
    pub fn new(axis: Point2<Field>, radius: f64, top: f64, sections: [MarkerSection; 3]) -> Self {
        Self { axis, radius, top, sections }
    }

    fn section_at(&self, height: f64) -> &MarkerSection {
        self.sections.iter().rev().find(|section| height >= section.from_height).unwrap_or(&self.sections[0])
    }

    /// The first hit along `ray` nearer than `max_distance`, from outside.
    #[inline]
    pub fn intersect(&self, ray: &PixelRay, max_distance: f64) -> Option<Hit> {
        let (dx, dy) = (ray.direction.x, ray.direction.y);
        let (ox, oy) = (ray.origin.x - self.axis.x, ray.origin.y - self.axis.y);
        let a = dx * dx + dy * dy;
        let mut best: Option<Hit> = None;
        if a > 1e-18 {
            let half_b = ox * dx + oy * dy;
            let c = ox * ox + oy * oy - self.radius * self.radius;
            let discriminant = half_b * half_b - a * c;
            if discriminant >= 0.0 {
                let distance = (-half_b - discriminant.sqrt()) / a;
                let height = ray.origin.z + distance * ray.direction.z;
                if distance > MIN_HIT_DISTANCE && distance < max_distance && (0.0..=self.top).contains(&height) {
                    let section = self.section_at(height);
                    let normal = Vector3::new(ox + distance * dx, oy + distance * dy, 0.0) / self.radius;
                    best = Some(Hit { distance, normal, surface: section.surface, object: section.object });
                }
            }
        }
        if best.is_none() && ray.origin.z > self.top && ray.direction.z < 0.0 {
            let distance = (self.top - ray.origin.z) / ray.direction.z;
            let (x, y) = (ox + distance * dx, oy + distance * dy);
            if distance > MIN_HIT_DISTANCE && distance < max_distance && x * x + y * y <= self.radius * self.radius {
                let upper = &self.sections[2];
                best = Some(Hit { distance, normal: Vector3::z_axis(), surface: upper.surface, object: upper.object });
            }
        }
        best
    }

    /// The box around the cylinder.
    pub fn bounds(&self) -> Bounds {
        Bounds {
            min: Point3::new(self.axis.x - self.radius, self.axis.y - self.radius, 0.0),
            max: Point3::new(self.axis.x + self.radius, self.axis.y + self.radius, self.top),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn marker() -> MarkerCylinder {
        let section = |from_height, surface, object| MarkerSection { from_height, surface, object };
        MarkerCylinder::new(
            Point2::new(1.0, 0.0),
            0.05,
            0.4,
            [section(0.0, Surface::MarkerBase, 5), section(0.2, Surface::Yellow, 6), section(0.3, Surface::Pink, 7)],
        )
    }

    #[test]
    fn each_height_shows_its_section_and_the_top_is_the_upper_band() {
        for (height, object) in [(0.1, 5), (0.25, 6), (0.35, 7)] {
            let ray = PixelRay { origin: Point3::new(0.0, 0.0, height), direction: Vector3::x_axis() };
            let hit = marker().intersect(&ray, f64::INFINITY).unwrap();
            assert_eq!(hit.object, object);
            assert!((hit.distance - 0.95).abs() < 1e-12);
        }
        let from_above = PixelRay { origin: Point3::new(1.0, 0.0, 1.0), direction: -Vector3::z_axis() };
        let hit = marker().intersect(&from_above, f64::INFINITY).unwrap();
        assert_eq!((hit.object, hit.normal), (7, Vector3::z_axis()));
        let over = PixelRay { origin: Point3::new(0.0, 0.0, 0.45), direction: Vector3::x_axis() };
        assert!(marker().intersect(&over, f64::INFINITY).is_none());
    }
}
