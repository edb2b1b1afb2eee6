//! A planar rigid transform between two frames, which is also the pose of one frame in another:
//! `robot_to_field: Isometry2<Robot, Field>` maps robot-frame points to field-frame points, and its
//! `(x, y, theta)` are where the robot stands and where it faces on the field.

use std::fmt;
use std::marker::PhantomData;
use std::ops::Mul;

use serde::{Deserialize, Serialize};

use crate::frames::Frame;
use crate::{Point2, Vector2, normalize_angle, sin_cos};

/// The pose of frame `From` in frame `To`: its origin `(x, y)` in metres and the heading `theta`
/// of its +x axis in radians, counter-clockwise positive, normalised to (-pi, pi].
#[derive(Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Isometry2<From, To> {
    x: f64,
    y: f64,
    theta: f64,
    #[serde(skip)]
    frames: PhantomData<fn(From) -> To>,
}

impl<From, To> Isometry2<From, To> {
    /// The pose with origin `(x, y)` and heading `theta` (normalised).
    pub fn new(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta: normalize_angle(theta), frames: PhantomData }
    }

    /// The transform that leaves points where they are (both frames coincide).
    pub fn identity() -> Self {
        Self::new(0.0, 0.0, 0.0)
    }

    /// The pose whose origin is `origin` and whose heading is `theta`.
    pub fn from_origin_and_heading(origin: Point2<To>, theta: f64) -> Self {
        Self::new(origin.x, origin.y, theta)
    }

    /// Origin x in `To`, metres.
    pub fn x(&self) -> f64 {
        self.x
    }

    /// Origin y in `To`, metres.
    pub fn y(&self) -> f64 {
        self.y
    }

    /// Heading of `From`'s +x axis in `To`, radians in (-pi, pi].
    pub fn theta(&self) -> f64 {
        self.theta
    }

    /// `From`'s origin, as a point of `To`.
    pub fn origin(&self) -> Point2<To> {
        Point2::new(self.x, self.y)
    }

    /// True when the three numbers are finite.
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.theta.is_finite()
    }

    /// Rotates a direction of `From` into `To`.
    pub fn rotate(&self, vector: Vector2<From>) -> Vector2<To> {
        let (sin, cos) = sin_cos(self.theta);
        Vector2::new(cos * vector.x - sin * vector.y, sin * vector.x + cos * vector.y)
    }

    /// Maps a point of `From` into `To`.
    pub fn transform(&self, point: Point2<From>) -> Point2<To> {
        self.origin() + self.rotate(point.coords())
    }

    /// The reverse transform: the pose of `To` in `From`.
    pub fn inverse(&self) -> Isometry2<To, From> {
        // The origin is turned back by the heading the inverse keeps (-theta normalised), so that
        // the two agree to the last bit, as they did in the untyped poses this replaces.
        let (sin, cos) = sin_cos(normalize_angle(-self.theta));
        let (back_x, back_y) = (-self.x, -self.y);
        Isometry2::new(cos * back_x - sin * back_y, sin * back_x + cos * back_y, -self.theta)
    }

    /// Maps a point of `To` back into `From`.
    pub fn inverse_transform(&self, point: Point2<To>) -> Point2<From> {
        let offset = point - self.origin();
        let (sin, cos) = sin_cos(self.theta);
        Point2::new(cos * offset.x + sin * offset.y, -sin * offset.x + cos * offset.y)
    }
}

impl<From, To> Clone for Isometry2<From, To> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<From, To> Copy for Isometry2<From, To> {}

impl<From, To> PartialEq for Isometry2<From, To> {
    fn eq(&self, other: &Self) -> bool {
        (self.x, self.y, self.theta) == (other.x, other.y, other.theta)
    }
}

impl<From, To> Default for Isometry2<From, To> {
    fn default() -> Self {
        Self::identity()
    }
}

impl<From: Frame, To: Frame> fmt::Debug for Isometry2<From, To> {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "{}_to_{}({}, {}, {})", From::NAME, To::NAME, self.x, self.y, self.theta)
    }
}

impl<From, To> Mul<Point2<From>> for Isometry2<From, To> {
    type Output = Point2<To>;

    fn mul(self, point: Point2<From>) -> Point2<To> {
        self.transform(point)
    }
}

impl<From, To> Mul<Vector2<From>> for Isometry2<From, To> {
    type Output = Vector2<To>;

    fn mul(self, vector: Vector2<From>) -> Vector2<To> {
        self.rotate(vector)
    }
}

/// `b_to_c * a_to_b` is `a_to_c`.
impl<A, B, C> Mul<Isometry2<A, B>> for Isometry2<B, C> {
    type Output = Isometry2<A, C>;

    #[expect(clippy::suspicious_arithmetic_impl, reason = "composing planar rotations adds their angles")]
    fn mul(self, a_to_b: Isometry2<A, B>) -> Isometry2<A, C> {
        let origin = self.transform(a_to_b.origin());
        Isometry2::from_origin_and_heading(origin, self.theta + a_to_b.theta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{Field, Robot};
    use proptest::prelude::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn a_robot_facing_left_sees_its_forward_point_to_the_left() {
        let robot_to_field = Isometry2::<Robot, Field>::new(1.0, 0.0, FRAC_PI_2);
        let ahead_in_field = robot_to_field * Point2::new(0.5, 0.0);
        assert!(ahead_in_field.distance(&Point2::new(1.0, 0.5)) < 1e-12);
        assert!(robot_to_field.inverse_transform(ahead_in_field).distance(&Point2::new(0.5, 0.0)) < 1e-12);
        assert_eq!(format!("{robot_to_field:?}"), format!("robot_to_field(1, 0, {FRAC_PI_2})"));
    }

    #[test]
    fn the_inverse_turns_the_origin_back_by_the_heading_it_keeps() {
        let robot_to_field = Isometry2::<Robot, Field>::new(1.5, -0.7, 0.0024);
        let field_to_robot = robot_to_field.inverse();
        assert_eq!(field_to_robot.rotate(-robot_to_field.origin().coords()), field_to_robot.origin().coords());
    }

    proptest! {
        #[test]
        fn inverse_undoes_compose_and_maps_back(
            x in -3.0f64..3.0, y in -3.0f64..3.0, theta in -4.0f64..4.0, px in -3.0f64..3.0, py in -3.0f64..3.0,
        ) {
            let robot_to_field = Isometry2::<Robot, Field>::new(x, y, theta);
            let identity: Isometry2<Robot, Robot> = robot_to_field.inverse() * robot_to_field;
            prop_assert!(identity.x().abs() < 1e-9 && identity.y().abs() < 1e-9 && identity.theta().abs() < 1e-9);
            let point = Point2::<Robot>::new(px, py);
            let round_trip = robot_to_field.inverse() * (robot_to_field * point);
            prop_assert!(round_trip.distance(&point) < 1e-9);
            prop_assert!(robot_to_field.inverse_transform(robot_to_field * point).distance(&point) < 1e-9);
        }
    }
}
