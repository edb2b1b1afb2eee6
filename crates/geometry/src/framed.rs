//! Points and vectors that carry their frame: `Point2<Field>`, `Vector3<Robot>` ... Arithmetic
//! works within one frame only; moving between frames takes a transform ([`crate::Isometry2`],
//! [`crate::Isometry3`]). Reading the coordinates goes through to the nalgebra value (`point.x`).

use std::fmt;
use std::marker::PhantomData;
use std::ops::{Add, AddAssign, Deref, Div, Mul, Neg, Sub, SubAssign};

use crate::frames::Frame;

/// A nalgebra value `T` tagged with the frame `F` it is expressed in.
#[repr(transparent)]
pub struct Framed<F, T> {
    /// The untyped value; taking it leaves the frame behind on purpose.
    pub inner: T,
    frame: PhantomData<F>,
}

/// A point in frame `F`, metres (pixels in [`crate::frames::Image`]).
pub type Point2<F> = Framed<F, nalgebra::Point2<f64>>;
/// A point in frame `F`, metres.
pub type Point3<F> = Framed<F, nalgebra::Point3<f64>>;
/// A displacement or direction in frame `F`.
pub type Vector2<F> = Framed<F, nalgebra::Vector2<f64>>;
/// A displacement or direction in frame `F`.
pub type Vector3<F> = Framed<F, nalgebra::Vector3<f64>>;

impl<F, T> Framed<F, T> {
    /// Tags `inner` as being in frame `F`.
    pub const fn wrap(inner: T) -> Self {
        Self { inner, frame: PhantomData }
    }
}

impl<F> Point2<F> {
    /// The point `(x, y)`.
    pub const fn new(x: f64, y: f64) -> Self {
        Self::wrap(nalgebra::Point2::new(x, y))
    }

    /// The frame's origin.
    pub fn origin() -> Self {
        Self::new(0.0, 0.0)
    }

    /// The vector from the origin to this point.
    pub fn coords(&self) -> Vector2<F> {
        Vector2::wrap(self.inner.coords)
    }

    /// Distance to `other`, in the frame's units.
    pub fn distance(&self, other: &Self) -> f64 {
        (self.inner - other.inner).norm()
    }

    /// The point `height` above this one.
    pub fn with_z(&self, height: f64) -> Point3<F> {
        Point3::new(self.inner.x, self.inner.y, height)
    }
}

impl<F> Point3<F> {
    /// The point `(x, y, z)`.
    pub const fn new(x: f64, y: f64, z: f64) -> Self {
        Self::wrap(nalgebra::Point3::new(x, y, z))
    }

    /// The frame's origin.
    pub fn origin() -> Self {
        Self::new(0.0, 0.0, 0.0)
    }

    /// The vector from the origin to this point.
    pub fn coords(&self) -> Vector3<F> {
        Vector3::wrap(self.inner.coords)
    }

    /// The point straight below or above this one on the plane `z = 0`.
    pub fn xy(&self) -> Point2<F> {
        Point2::new(self.inner.x, self.inner.y)
    }

    /// Distance to `other`, in the frame's units.
    pub fn distance(&self, other: &Self) -> f64 {
        (self.inner - other.inner).norm()
    }
}

impl<F> Vector2<F> {
    /// The vector `(x, y)`.
    pub const fn new(x: f64, y: f64) -> Self {
        Self::wrap(nalgebra::Vector2::new(x, y))
    }

    /// The zero vector.
    pub fn zeros() -> Self {
        Self::new(0.0, 0.0)
    }

    /// The scalar product with another vector of the same frame.
    pub fn dot(&self, other: &Self) -> f64 {
        self.inner.dot(&other.inner)
    }

    /// This vector scaled to unit length (NaN for the zero vector).
    pub fn normalize(&self) -> Self {
        Self::wrap(self.inner.normalize())
    }

    /// This vector scaled to unit length, or `None` when its length is at most `min_norm`.
    pub fn try_normalize(&self, min_norm: f64) -> Option<Self> {
        self.inner.try_normalize(min_norm).map(Self::wrap)
    }

    /// The direction of this vector, radians counter-clockwise from +x.
    pub fn angle(&self) -> f64 {
        self.inner.y.atan2(self.inner.x)
    }

    /// The unsigned angle between this vector and another of the same frame, radians in [0, pi].
    pub fn angle_between(&self, other: &Self) -> f64 {
        self.inner.angle(&other.inner)
    }

    /// The vector with this one's z = 0 plane components and the given z.
    pub fn with_z(&self, z: f64) -> Vector3<F> {
        Vector3::new(self.inner.x, self.inner.y, z)
    }
}

impl<F> Vector3<F> {
    /// The vector `(x, y, z)`.
    pub const fn new(x: f64, y: f64, z: f64) -> Self {
        Self::wrap(nalgebra::Vector3::new(x, y, z))
    }

    /// The zero vector.
    pub fn zeros() -> Self {
        Self::new(0.0, 0.0, 0.0)
    }

    /// The frame's +x unit vector.
    pub fn x_axis() -> Self {
        Self::new(1.0, 0.0, 0.0)
    }

    /// The frame's +y unit vector (left, in every frame of the design but the image).
    pub fn y_axis() -> Self {
        Self::new(0.0, 1.0, 0.0)
    }

    /// The frame's +z unit vector (up, in every frame of the design but the image).
    pub fn z_axis() -> Self {
        Self::new(0.0, 0.0, 1.0)
    }

    /// The scalar product with another vector of the same frame.
    pub fn dot(&self, other: &Self) -> f64 {
        self.inner.dot(&other.inner)
    }

    /// The vector product with another vector of the same frame.
    pub fn cross(&self, other: &Self) -> Self {
        Self::wrap(self.inner.cross(&other.inner))
    }

    /// The unsigned angle between this vector and another of the same frame, radians in [0, pi].
    pub fn angle_between(&self, other: &Self) -> f64 {
        self.inner.angle(&other.inner)
    }

    /// This vector scaled to unit length (NaN for the zero vector).
    pub fn normalize(&self) -> Self {
        Self::wrap(self.inner.normalize())
    }

    /// This vector scaled to unit length, or `None` when its length is at most `min_norm`.
    pub fn try_normalize(&self, min_norm: f64) -> Option<Self> {
        self.inner.try_normalize(min_norm).map(Self::wrap)
    }

    /// The components in the plane `z = 0`.
    pub fn xy(&self) -> Vector2<F> {
        Vector2::new(self.inner.x, self.inner.y)
    }
}

impl<F, T> Deref for Framed<F, T> {
    type Target = T;

    fn deref(&self) -> &T {
        &self.inner
    }
}

impl<F, T: Clone> Clone for Framed<F, T> {
    fn clone(&self) -> Self {
        Self::wrap(self.inner.clone())
    }
}

impl<F, T: Copy> Copy for Framed<F, T> {}

impl<F, T: PartialEq> PartialEq for Framed<F, T> {
    fn eq(&self, other: &Self) -> bool {
        self.inner == other.inner
    }
}

impl<F: Frame, T: fmt::Debug> fmt::Debug for Framed<F, T> {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "{}:{:?}", F::NAME, self.inner)
    }
}

impl<F: Frame, T: fmt::Display> fmt::Display for Framed<F, T> {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "{}:{}", F::NAME, self.inner)
    }
}

impl<F, T: Default> Default for Framed<F, T> {
    fn default() -> Self {
        Self::wrap(T::default())
    }
}

impl<F, T: Add<U>, U> Add<Framed<F, U>> for Framed<F, T> {
    type Output = Framed<F, T::Output>;

    fn add(self, other: Framed<F, U>) -> Self::Output {
        Framed::wrap(self.inner + other.inner)
    }
}

impl<F, T: Sub<U>, U> Sub<Framed<F, U>> for Framed<F, T> {
    type Output = Framed<F, T::Output>;

    fn sub(self, other: Framed<F, U>) -> Self::Output {
        Framed::wrap(self.inner - other.inner)
    }
}

impl<F, T: AddAssign<U>, U> AddAssign<Framed<F, U>> for Framed<F, T> {
    fn add_assign(&mut self, other: Framed<F, U>) {
        self.inner += other.inner;
    }
}

impl<F, T: SubAssign<U>, U> SubAssign<Framed<F, U>> for Framed<F, T> {
    fn sub_assign(&mut self, other: Framed<F, U>) {
        self.inner -= other.inner;
    }
}

impl<F, T: Mul<f64>> Mul<f64> for Framed<F, T> {
    type Output = Framed<F, T::Output>;

    fn mul(self, factor: f64) -> Self::Output {
        Framed::wrap(self.inner * factor)
    }
}

impl<F, T: Div<f64>> Div<f64> for Framed<F, T> {
    type Output = Framed<F, T::Output>;

    fn div(self, divisor: f64) -> Self::Output {
        Framed::wrap(self.inner / divisor)
    }
}

impl<F, T: Neg> Neg for Framed<F, T> {
    type Output = Framed<F, T::Output>;

    fn neg(self) -> Self::Output {
        Framed::wrap(-self.inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{Field, Robot};

    #[test]
    fn arithmetic_stays_in_the_frame_and_reads_through() {
        let a = Point2::<Field>::new(1.0, 2.0);
        let b = Point2::<Field>::new(4.0, 6.0);
        let between: Vector2<Field> = b - a;
        assert_eq!(between.norm(), 5.0);
        assert_eq!(a + between * 2.0, Point2::new(7.0, 10.0));
        assert_eq!((a.x, a.y), (1.0, 2.0));
        assert_eq!(a.distance(&b), 5.0);
        assert_eq!(format!("{a:?}"), "field:[1.0, 2.0]");
        let up = Vector3::<Robot>::z_axis();
        assert_eq!(up.cross(&Vector3::x_axis()), Vector3::new(0.0, 1.0, 0.0));
        assert_eq!(Point3::<Robot>::new(1.0, 2.0, 3.0).xy(), Point2::new(1.0, 2.0));
        assert_eq!(std::mem::size_of::<Point3<Robot>>(), std::mem::size_of::<nalgebra::Point3<f64>>());
    }

    #[test]
    fn angles_between_vectors_are_unsigned_and_the_y_axis_is_left() {
        let ahead = Vector3::<Robot>::x_axis();
        assert_eq!(ahead.cross(&Vector3::y_axis()), Vector3::z_axis());
        assert!((ahead.angle_between(&Vector3::new(0.0, -2.0, 0.0)) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let right = Vector2::<Field>::new(1.0, -1.0);
        assert!((right.angle_between(&Vector2::new(1.0, 1.0)) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((Vector2::<Field>::new(0.0, 1.0).angle_between(&right) - 0.75 * std::f64::consts::PI).abs() < 1e-12);
    }
}
