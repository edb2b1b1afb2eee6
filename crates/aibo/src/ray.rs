//! A half-line from the lens, and where it meets a horizontal plane.

use cmpack_geometry::frames::Frame;
use cmpack_geometry::{Point3, Vector3};

/// A ray `origin + s * direction`, `s >= 0`, in frame `F` (the robot frame when it comes from
/// [`crate::CameraModel::ray_through`]); `direction` has unit length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray<F: Frame> {
    /// Start point, metres.
    pub origin: Point3<F>,
    /// Unit direction.
    pub direction: Vector3<F>,
}

impl<F: Frame> Ray<F> {
    /// The point at distance `distance` along the ray.
    pub fn at(&self, distance: f64) -> Point3<F> {
        self.origin + self.direction * distance
    }

    /// Where the ray meets the plane `z = height`, if it does at a positive distance.
    pub fn intersect_horizontal_plane(&self, height: f64) -> Option<Point3<F>> {
        let distance = (height - self.origin.z) / self.direction.z;
        (distance.is_finite() && distance > 0.0).then(|| self.at(distance))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::frames::Robot;

    #[test]
    fn a_downward_ray_meets_the_ground_and_a_level_one_does_not() {
        let origin = Point3::<Robot>::new(0.0, 0.0, 0.2);
        let down = Ray { origin, direction: Vector3::new(1.0, 0.0, -1.0).normalize() };
        let ground = down.intersect_horizontal_plane(0.0).unwrap();
        assert!((ground - Point3::new(0.2, 0.0, 0.0)).norm() < 1e-12);
        assert!(down.intersect_horizontal_plane(0.5).is_none());
        let level = Ray { origin, direction: Vector3::x_axis() };
        assert!(level.intersect_horizontal_plane(0.0).is_none());
    }
}
