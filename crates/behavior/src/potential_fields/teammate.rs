//! Eq. 4, teammate repulsion: `P_teammate = max(0, c3 - k3 * d_teammate)`, summed over the robots
//! the supporter avoids (the primary attacker and the other teammates). Both supporters use it.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use super::PotentialScene;
use super::profiles::linear_fall_off;

/// The teammate term's constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TeammateRepulsion {
    /// `c3`: the potential at a teammate's position.
    pub at_teammate: f64,
    /// `k3`: how fast it falls off away from the teammate, per metre.
    pub slope: f64,
}

impl Default for TeammateRepulsion {
    fn default() -> Self {
        Self { at_teammate: 1.0, slope: 2.0 }
    }
}

impl TeammateRepulsion {
    /// The term at `point`: one fall-off per robot avoided, added.
    pub fn potential(&self, point: Point2<FieldFrame>, scene: &PotentialScene) -> f64 {
        scene.robots_to_avoid().map(|robot| linear_fall_off(self.at_teammate, self.slope, point.distance(&robot))).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_field::Field;

    #[test]
    fn each_robot_repels_within_c3_over_k3_and_the_repulsions_add() {
        let scene = PotentialScene::new(
            &Field::default(),
            Point2::new(0.0, 0.0),
            Some(Point2::new(0.0, 0.0)),
            vec![Point2::new(0.6, 0.0)],
        )
        .unwrap();
        let term = TeammateRepulsion::default();
        let at = |x: f64, y: f64| term.potential(Point2::new(x, y), &scene);
        assert!((at(0.0, 0.0) - 1.0).abs() < 1e-12);
        assert!((at(-0.25, 0.0) - 0.5).abs() < 1e-12);
        assert!((at(0.3, 0.0) - 0.8).abs() < 1e-12);
        assert_eq!(at(0.0, 0.5), 0.0);
        assert_eq!(at(-1.0, 1.0), 0.0);
    }
}
