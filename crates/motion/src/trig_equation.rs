//! The CMPack'02 report's primitive `F(a, b, d)`: the angles `x` with `a sin(x) + b cos(x) = d`,
//! returned as `(cos x, sin x)` pairs so that callers need no trigonometric call to use them.

/// Relative slack on `d^2 <= a^2 + b^2` that still counts as one (double) root: rounding at the
/// edge of the workspace must not turn a reachable target into an unreachable one.
const TANGENT_SLACK: f64 = 1e-12;

/// A unit direction `(cos x, sin x)` standing for the angle `x`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitAngle {
    /// `cos x`.
    pub cos: f64,
    /// `sin x`.
    pub sin: f64,
}

impl UnitAngle {
    /// The angle itself, in (-pi, pi].
    #[inline]
    pub fn angle(self) -> f64 {
        crate::fast_atan2::fast_atan2(self.sin, self.cos)
    }
}

/// The equation `a sin(x) + b cos(x) = d` for fixed `a` and `b`, ready to solve for many `d`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SinCosEquation {
    a: f64,
    b: f64,
    radius_squared: f64,
    inverse_radius_squared: f64,
}

impl SinCosEquation {
    /// The equation with coefficients `a` (of `sin x`) and `b` (of `cos x`).
    #[inline]
    pub fn new(a: f64, b: f64) -> Self {
        let radius_squared = a * a + b * b;
        Self { a, b, radius_squared, inverse_radius_squared: 1.0 / radius_squared }
    }

    /// `sqrt(a^2 + b^2)`: the largest `|d|` with a root.
    pub fn amplitude(&self) -> f64 {
        self.radius_squared.sqrt()
    }

    /// The roots for `d`: none when `|d| > sqrt(a^2 + b^2)` (or `a = b = 0`), otherwise two
    /// (equal when the line is tangent to the circle).
    #[inline]
    pub fn roots(&self, d: f64) -> Option<[UnitAngle; 2]> {
        let discriminant = self.radius_squared - d * d;
        if !(self.radius_squared > f64::MIN_POSITIVE && discriminant >= -TANGENT_SLACK * self.radius_squared) {
            return None;
        }
        let root = discriminant.max(0.0).sqrt();
        let (a, b, inverse) = (self.a, self.b, self.inverse_radius_squared);
        Some([
            UnitAngle { cos: (b * d - a * root) * inverse, sin: (a * d + b * root) * inverse },
            UnitAngle { cos: (b * d + a * root) * inverse, sin: (a * d - b * root) * inverse },
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn a_distance_beyond_the_amplitude_has_no_root() {
        assert!(SinCosEquation::new(1.0, 1.0).roots(1.5).is_none());
        assert!(SinCosEquation::new(0.0, 0.0).roots(0.0).is_none());
    }

    #[test]
    fn sin_x_equals_one_half_gives_thirty_and_one_fifty_degrees() {
        let [first, second] = SinCosEquation::new(1.0, 0.0).roots(0.5).unwrap();
        let mut degrees = [first.angle().to_degrees(), second.angle().to_degrees()];
        degrees.sort_by(f64::total_cmp);
        assert!((degrees[0] - 30.0).abs() < 1e-9 && (degrees[1] - 150.0).abs() < 1e-9, "{degrees:?}");
    }

    proptest! {
        #[test]
        fn both_roots_satisfy_the_equation_and_one_is_the_source(
            a in -2.0f64..2.0, b in -2.0f64..2.0, x in -3.1f64..3.1,
        ) {
            prop_assume!(a * a + b * b > 1e-6);
            let d = a * x.sin() + b * x.cos();
            let roots = SinCosEquation::new(a, b).roots(d).unwrap();
            for root in roots {
                prop_assert!((a * root.sin + b * root.cos - d).abs() < 1e-9);
                prop_assert!((root.cos.hypot(root.sin) - 1.0).abs() < 1e-9);
            }
            let found = roots.iter().any(|root| (root.cos - x.cos()).abs() < 1e-6 && (root.sin - x.sin()).abs() < 1e-6);
            prop_assert!(found);
        }
    }
}
