//! Eq. 2, wall repulsion: `P_wall = max(0, c1 - k1 * d_wall)`, where `d_wall` is the distance to
//! the nearest wall or to the own team's defence zone (only the goalie may be inside it). Both
//! supporters use it.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use super::PotentialScene;
use super::profiles::linear_fall_off;

/// The wall term's constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WallRepulsion {
    /// `c1`: the potential at a wall or at the defence zone's edge.
    pub at_wall: f64,
    /// `k1`: how fast it falls off away from them, per metre.
    pub slope: f64,
}

impl Default for WallRepulsion {
    fn default() -> Self {
        Self { at_wall: 1.0, slope: 4.0 }
    }
}

impl WallRepulsion {
    /// The term at `point`. Beyond a wall or inside the zone `d_wall` is negative, so the term
    /// keeps rising there and the descent never leads in.
    pub fn potential(&self, point: Point2<FieldFrame>, scene: &PotentialScene) -> f64 {
        let to_wall = scene.carpet().distance_inside(point);
        let to_zone = scene.defence_zone().distance_outside(point);
        linear_fall_off(self.at_wall, self.slope, to_wall.min(to_zone))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::potential_fields::scene::ball_only_scene;

    #[test]
    fn c1_at_a_wall_and_the_zone_falling_to_zero_at_c1_over_k1() {
        let (wall, scene) = (WallRepulsion::default(), ball_only_scene(0.0, 0.0));
        let at = |x: f64, y: f64| wall.potential(Point2::new(x, y), &scene);
        assert_eq!(at(2.2, 0.0), 1.0);
        assert_eq!(at(0.0, -1.45), 1.0);
        assert!((at(-1.7, 0.0) - 1.0).abs() < 1e-12);
        assert!((at(0.0, 1.35) - 0.6).abs() < 1e-12);
        assert!((at(-1.6, 0.0) - 0.6).abs() < 1e-12);
        assert_eq!(at(0.0, 1.2), 0.0);
        assert_eq!(at(0.0, 0.0), 0.0);
        assert!(at(-2.0, 0.0) > 1.0 && at(2.3, 0.0) > 1.0);
    }
}
