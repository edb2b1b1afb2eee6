//! Cubic Hermite segments: the curve from one point and velocity to another over a duration.

use std::ops::{Add, Mul};

/// The cubic that leaves `start` with velocity `start_velocity` and arrives at `end` with
/// `end_velocity` after `duration` seconds; works for scalars and nalgebra vectors alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HermiteSegment<T> {
    /// Value at the start.
    pub start: T,
    /// Derivative at the start, per second.
    pub start_velocity: T,
    /// Value at the end.
    pub end: T,
    /// Derivative at the end, per second.
    pub end_velocity: T,
    /// Length of the segment, seconds (positive).
    pub duration: f64,
}

impl<T> HermiteSegment<T>
where
    T: Copy + Add<Output = T> + Mul<f64, Output = T>,
{
    /// The value `elapsed` seconds after the start; clamped to the segment's ends.
    pub fn value(&self, elapsed: f64) -> T {
        let s = (elapsed / self.duration).clamp(0.0, 1.0);
        let (s2, s3) = (s * s, s * s * s);
        let start_weight = 2.0 * s3 - 3.0 * s2 + 1.0;
        let start_velocity_weight = (s3 - 2.0 * s2 + s) * self.duration;
        let end_weight = -2.0 * s3 + 3.0 * s2;
        let end_velocity_weight = (s3 - s2) * self.duration;
        self.start * start_weight
            + self.start_velocity * start_velocity_weight
            + self.end * end_weight
            + self.end_velocity * end_velocity_weight
    }

    /// The derivative `elapsed` seconds after the start, per second; clamped to the ends.
    pub fn velocity(&self, elapsed: f64) -> T {
        let s = (elapsed / self.duration).clamp(0.0, 1.0);
        let s2 = s * s;
        let start_weight = (6.0 * s2 - 6.0 * s) / self.duration;
        let start_velocity_weight = 3.0 * s2 - 4.0 * s + 1.0;
        let end_weight = (-6.0 * s2 + 6.0 * s) / self.duration;
        let end_velocity_weight = 3.0 * s2 - 2.0 * s;
        self.start * start_weight
            + self.start_velocity * start_velocity_weight
            + self.end * end_weight
            + self.end_velocity * end_velocity_weight
    }
}

/// The ease of a rest-to-rest move: the Hermite segment from 0 to 1 with zero end velocities,
/// at `fraction` of the way through (clamped to [0, 1]).
pub fn smooth_step(fraction: f64) -> f64 {
    HermiteSegment { start: 0.0, start_velocity: 0.0, end: 1.0, end_velocity: 0.0, duration: 1.0 }.value(fraction)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;
    use proptest::prelude::*;

    #[test]
    fn ends_and_end_velocities_are_met() {
        let segment = HermiteSegment {
            start: Vector3::new(0.0, 1.0, 0.0),
            start_velocity: Vector3::new(0.5, 0.0, 1.0),
            end: Vector3::new(0.1, 1.0, 0.0),
            end_velocity: Vector3::new(0.0, 0.0, -1.0),
            duration: 0.2,
        };
        assert!((segment.value(0.0) - segment.start).norm() < 1e-12);
        assert!((segment.value(0.2) - segment.end).norm() < 1e-12);
        assert!((segment.velocity(0.0) - segment.start_velocity).norm() < 1e-12);
        assert!((segment.velocity(0.2) - segment.end_velocity).norm() < 1e-12);
        assert_eq!(smooth_step(0.5), 0.5);
    }

    proptest! {
        #[test]
        fn velocity_is_the_derivative_of_value(
            start in -1.0f64..1.0, start_velocity in -3.0f64..3.0, end in -1.0f64..1.0,
            end_velocity in -3.0f64..3.0, duration in 0.05f64..2.0, fraction in 0.01f64..0.99,
        ) {
            let segment = HermiteSegment { start, start_velocity, end, end_velocity, duration };
            let (time, step) = (fraction * duration, 1e-6 * duration);
            let numeric = (segment.value(time + step) - segment.value(time - step)) / (2.0 * step);
            prop_assert!((numeric - segment.velocity(time)).abs() < 1e-5);
        }
    }
}
