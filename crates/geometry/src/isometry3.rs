//! A rigid transform in space between two frames: `camera_to_robot: Isometry3<Camera, Robot>` maps
//! camera-frame points to robot-frame points; its rotation's columns are the camera's axes.

use std::fmt;
use std::marker::PhantomData;
use std::ops::Mul;

use nalgebra::{IsometryMatrix3, Rotation3, Translation3};

use crate::frames::Frame;
use crate::{Isometry2, Point3, Vector3};

/// The pose of frame `From` in frame `To`.
pub struct Isometry3<From, To> {
    inner: IsometryMatrix3<f64>,
    frames: PhantomData<fn(From) -> To>,
}

impl<From, To> Isometry3<From, To> {
    /// The transform that puts `From`'s origin at `origin` with its axes turned by `rotation`
    /// (the rotation's columns are `From`'s axes in `To`).
    pub fn from_parts(origin: Point3<To>, rotation: Rotation3<f64>) -> Self {
        Self::wrap(IsometryMatrix3::from_parts(Translation3::from(origin.inner.coords), rotation))
    }

    /// Tags an untyped transform as mapping `From` to `To`.
    pub fn wrap(inner: IsometryMatrix3<f64>) -> Self {
        Self { inner, frames: PhantomData }
    }

    /// The untyped transform.
    pub fn inner(&self) -> &IsometryMatrix3<f64> {
        &self.inner
    }

    /// The transform that leaves points where they are.
    pub fn identity() -> Self {
        Self::wrap(IsometryMatrix3::identity())
    }

    /// `From`'s origin, as a point of `To`.
    pub fn origin(&self) -> Point3<To> {
        Point3::wrap(self.inner.translation.vector.into())
    }

    /// The rotation from `From`'s axes to `To`'s.
    pub fn rotation(&self) -> &Rotation3<f64> {
        &self.inner.rotation
    }

    /// Rotates a direction of `From` into `To`.
    pub fn rotate(&self, vector: Vector3<From>) -> Vector3<To> {
        Vector3::wrap(self.inner.rotation * vector.inner)
    }

    /// Rotates a direction of `To` back into `From`.
    pub fn inverse_rotate(&self, vector: Vector3<To>) -> Vector3<From> {
        Vector3::wrap(self.inner.rotation.inverse_transform_vector(&vector.inner))
    }

    /// Maps a point of `From` into `To`.
    pub fn transform(&self, point: Point3<From>) -> Point3<To> {
        Point3::wrap(self.inner.transform_point(&point.inner))
    }

    /// Maps a point of `To` back into `From`.
    pub fn inverse_transform(&self, point: Point3<To>) -> Point3<From> {
        Point3::wrap(self.inner.inverse_transform_point(&point.inner))
    }

    /// The reverse transform: the pose of `To` in `From`.
    pub fn inverse(&self) -> Isometry3<To, From> {
        Isometry3::wrap(self.inner.inverse())
    }
}

impl<From, To> Isometry2<From, To> {
    /// The same pose in space: a rotation about z by `theta` and a shift in the plane `z = 0`.
    pub fn to_3d(&self) -> Isometry3<From, To> {
        Isometry3::from_parts(self.origin().with_z(0.0), crate::rotation_z(self.theta()))
    }
}

impl<From, To> Clone for Isometry3<From, To> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<From, To> Copy for Isometry3<From, To> {}

impl<From, To> PartialEq for Isometry3<From, To> {
    fn eq(&self, other: &Self) -> bool {
        self.inner == other.inner
    }
}

impl<From: Frame, To: Frame> fmt::Debug for Isometry3<From, To> {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "{}_to_{}({:?})", From::NAME, To::NAME, self.inner)
    }
}

impl<From, To> Mul<Point3<From>> for Isometry3<From, To> {
    type Output = Point3<To>;

    fn mul(self, point: Point3<From>) -> Point3<To> {
        self.transform(point)
    }
}

impl<From, To> Mul<Vector3<From>> for Isometry3<From, To> {
    type Output = Vector3<To>;

    fn mul(self, vector: Vector3<From>) -> Vector3<To> {
        self.rotate(vector)
    }
}

/// `b_to_c * a_to_b` is `a_to_c`.
impl<A, B, C> Mul<Isometry3<A, B>> for Isometry3<B, C> {
    type Output = Isometry3<A, C>;

    fn mul(self, a_to_b: Isometry3<A, B>) -> Isometry3<A, C> {
        Isometry3::wrap(self.inner * a_to_b.inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{Camera, Field, Robot};
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn a_camera_looking_left_sees_its_optical_axis_along_robot_y() {
        let camera_to_robot =
            Isometry3::<Camera, Robot>::from_parts(Point3::new(0.1, 0.0, 0.2), crate::rotation_z(FRAC_PI_2));
        let ahead = camera_to_robot * Point3::new(1.0, 0.0, 0.0);
        assert!(ahead.distance(&Point3::new(0.1, 1.0, 0.2)) < 1e-12);
        assert!(camera_to_robot.inverse_transform(ahead).distance(&Point3::new(1.0, 0.0, 0.0)) < 1e-12);
        let robot_to_field = Isometry2::<Robot, Field>::new(1.0, 2.0, FRAC_PI_2).to_3d();
        let camera_to_field: Isometry3<Camera, Field> = robot_to_field * camera_to_robot;
        let in_field = camera_to_field * Point3::new(1.0, 0.0, 0.0);
        assert!(in_field.distance(&Point3::new(0.0, 2.1, 0.2)) < 1e-12, "{in_field}");
        let back: Vector3<Camera> = camera_to_field.inverse_rotate(camera_to_field.rotate(Vector3::x_axis()));
        assert!((back - Vector3::x_axis()).norm() < 1e-12);
    }
}
