//! A joint limit prepared for the closed-form IK: membership of an angle given as `(cos, sin)`
//! is one dot product with the range's centre direction, so pruning needs no `atan2`.

use cmpack_aibo::JointLimit;

/// Slack on the limit tests, radians (or its cosine equivalent): rounding must not reject an
/// angle that lies exactly on a limit.
const LIMIT_SLACK: f64 = 1e-9;

/// A joint limit with the cosine test precomputed (valid for ranges narrower than a full turn).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointRange {
    limit: JointLimit,
    centre_cos: f64,
    centre_sin: f64,
    /// `cos(half width)` less the slack: the least `cos(angle - centre)` inside the range.
    least_centre_cos: f64,
}

impl JointRange {
    /// Prepares `limit`.
    pub fn new(limit: JointLimit) -> Self {
        let centre = (limit.min + limit.max) / 2.0;
        let half_width = ((limit.max - limit.min) / 2.0).clamp(0.0, std::f64::consts::PI);
        Self {
            limit,
            centre_cos: centre.cos(),
            centre_sin: centre.sin(),
            least_centre_cos: half_width.cos() - LIMIT_SLACK,
        }
    }

    /// The limit itself.
    pub fn limit(&self) -> JointLimit {
        self.limit
    }

    /// True when the angle whose cosine and sine are given lies in the range (with slack):
    /// `cos(angle - centre) >= cos(half width)`.
    #[inline]
    pub fn contains_unit(&self, angle: crate::trig_equation::UnitAngle) -> bool {
        angle.cos * self.centre_cos + angle.sin * self.centre_sin >= self.least_centre_cos
    }

    /// The same test for an angle given as `(scale cos, scale sin)` with `scale > 0`, or any
    /// angle when `scale` is zero (the direction is then undetermined and every angle fits).
    #[inline]
    pub fn contains_scaled(&self, scaled_cos: f64, scaled_sin: f64, scale: f64) -> bool {
        scaled_cos * self.centre_cos + scaled_sin * self.centre_sin >= self.least_centre_cos * scale
    }

    /// `angle` moved into the range; only for angles that passed a `contains` test, so that
    /// rounding never yields an output a hair outside the limits.
    #[inline]
    pub fn clamp(&self, angle: f64) -> f64 {
        angle.clamp(self.limit.min, self.limit.max)
    }
}
