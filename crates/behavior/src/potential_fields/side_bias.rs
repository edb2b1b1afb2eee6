//! Eq. 9, side bias: `P_side_bias = max(0, k8 * offset_robot * offset_ball / (width_field / 2))`,
//! where an offset is the signed distance from the line between the goal centres (the field's x
//! axis; positive to the left). Zero across the field from the ball, it puts the offensive
//! supporter on the other side from the primary attacker.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use super::PotentialScene;

/// The side bias's constant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SideBias {
    /// `k8`: the potential per metre of offset on the ball's side, for a ball at the wall.
    pub slope: f64,
}

impl Default for SideBias {
    fn default() -> Self {
        Self { slope: 1.0 }
    }
}

impl SideBias {
    /// The term at `point`.
    pub fn potential(&self, point: Point2<FieldFrame>, scene: &PotentialScene) -> f64 {
        let ball_side = scene.ball().y / scene.carpet().half_width;
        (self.slope * point.y * ball_side).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::potential_fields::scene::ball_only_scene;

    #[test]
    fn zero_across_the_field_from_the_ball_and_growing_with_both_offsets_on_its_side() {
        let term = SideBias::default();
        let scene = ball_only_scene(0.0, 0.725);
        let at = |x: f64, y: f64| term.potential(Point2::new(x, y), &scene);
        assert_eq!(at(0.0, -0.8), 0.0);
        assert_eq!(at(1.0, 0.0), 0.0);
        assert!((at(0.0, 1.0) - 0.5).abs() < 1e-12);
        let ball_at_the_wall = ball_only_scene(0.0, -1.45);
        assert!((term.potential(Point2::new(0.0, -1.0), &ball_at_the_wall) - 1.0).abs() < 1e-12);
        let ball_in_the_middle = ball_only_scene(0.0, 0.0);
        assert_eq!(term.potential(Point2::new(0.0, 1.0), &ball_in_the_middle), 0.0);
    }
}
