//! Eq. 5, forward bias: `P_forward_bias = max(0, k4 * d_behind_ball)`, where `d_behind_ball` is how
//! far the point is behind the ball towards the own goal (`ball.x - x`). It keeps the offensive
//! supporter level with the ball or ahead of it.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use super::PotentialScene;

/// The forward bias's constant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ForwardBias {
    /// `k4`: the potential per metre behind the ball.
    pub slope: f64,
}

impl Default for ForwardBias {
    fn default() -> Self {
        Self { slope: 2.0 }
    }
}

impl ForwardBias {
    /// The term at `point`.
    pub fn potential(&self, point: Point2<FieldFrame>, scene: &PotentialScene) -> f64 {
        (self.slope * (scene.ball().x - point.x)).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::potential_fields::scene::ball_only_scene;

    #[test]
    fn zero_level_with_or_ahead_of_the_ball_and_k4_per_metre_behind() {
        let (term, scene) = (ForwardBias::default(), ball_only_scene(0.5, 0.2));
        let at = |x: f64, y: f64| term.potential(Point2::new(x, y), &scene);
        assert_eq!(at(0.5, -1.0), 0.0);
        assert_eq!(at(2.0, 0.2), 0.0);
        assert!((at(0.0, 0.2) - 1.0).abs() < 1e-12);
        assert!((at(-0.5, 1.0) - 2.0).abs() < 1e-12);
    }
}
