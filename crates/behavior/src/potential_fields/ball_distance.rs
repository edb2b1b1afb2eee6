//! Eq. 3, the ball's equilibrium distance: `P_ball = |c2 - d_ball| * k2`. The offensive supporter
//! keeps `c2` from the ball.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use super::PotentialScene;
use super::profiles::equilibrium_well;

/// The ball term's constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BallDistance {
    /// `c2`: the equilibrium distance from the ball, metres.
    pub equilibrium: f64,
    /// `k2`: how fast the potential rises away from it, per metre.
    pub slope: f64,
}

impl Default for BallDistance {
    fn default() -> Self {
        Self { equilibrium: 0.8, slope: 1.0 }
    }
}

impl BallDistance {
    /// The term at `point`.
    pub fn potential(&self, point: Point2<FieldFrame>, scene: &PotentialScene) -> f64 {
        equilibrium_well(self.equilibrium, self.slope, point.distance(&scene.ball()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::potential_fields::scene::ball_only_scene;

    #[test]
    fn zero_on_the_circle_of_c2_rising_by_k2_either_way() {
        let (term, scene) = (BallDistance::default(), ball_only_scene(0.5, 0.2));
        let at = |x: f64, y: f64| term.potential(Point2::new(x, y), &scene);
        assert!(at(1.3, 0.2).abs() < 1e-12 && at(0.5, -0.6).abs() < 1e-12);
        assert!((at(0.5, 0.2) - 0.8).abs() < 1e-12);
        assert!((at(1.8, 0.2) - 0.5).abs() < 1e-12);
        assert!((at(0.5, 0.5) - 0.5).abs() < 1e-12);
    }
}
