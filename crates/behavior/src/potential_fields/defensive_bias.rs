//! Eq. 6, defensive bias: `P_defensive_bias = k5 * d_from_goalline`, rising linearly up the field
//! away from the own goal line. It keeps the defensive supporter near its goal.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use super::PotentialScene;

/// The defensive bias's constant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DefensiveBias {
    /// `k5`: the potential per metre from the own goal line.
    pub slope: f64,
}

impl Default for DefensiveBias {
    fn default() -> Self {
        Self { slope: 0.5 }
    }
}

impl DefensiveBias {
    /// The term at `point`; zero on the goal line and (bounded at zero) behind it.
    pub fn potential(&self, point: Point2<FieldFrame>, scene: &PotentialScene) -> f64 {
        (self.slope * (point.x - scene.own_goal_centre().x)).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::potential_fields::scene::ball_only_scene;

    #[test]
    fn zero_at_the_own_goal_line_and_k5_per_metre_up_the_field() {
        let (term, scene) = (DefensiveBias::default(), ball_only_scene(0.5, 0.2));
        let at = |x: f64, y: f64| term.potential(Point2::new(x, y), &scene);
        assert_eq!(at(-2.2, 0.7), 0.0);
        assert!((at(-1.2, 0.0) - 0.5).abs() < 1e-12);
        assert!((at(2.2, -1.0) - 2.2).abs() < 1e-12);
        assert_eq!(at(-2.3, 0.0), 0.0);
    }
}
