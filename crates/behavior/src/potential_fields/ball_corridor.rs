//! Eq. 7, the ball corridor: `P_ball_corridor = |c6 - d_shot_path| * k6`, where the shot path is the
//! segment from the ball to the centre of the attacked goal's line. The offensive supporter keeps
//! out of the shot but near enough to its path to recover a ball that stops short.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use super::PotentialScene;
use super::profiles::equilibrium_well;
use super::segment::distance_to_segment;

/// The ball corridor's constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BallCorridor {
    /// `c6`: the equilibrium distance from the shot path, metres.
    pub equilibrium: f64,
    /// `k6`: how fast the potential rises away from it, per metre.
    pub slope: f64,
}

impl Default for BallCorridor {
    fn default() -> Self {
        Self { equilibrium: 0.5, slope: 0.5 }
    }
}

impl BallCorridor {
    /// The term at `point`.
    pub fn potential(&self, point: Point2<FieldFrame>, scene: &PotentialScene) -> f64 {
        let to_shot_path = distance_to_segment(point, scene.ball(), scene.attacked_goal_centre());
        equilibrium_well(self.equilibrium, self.slope, to_shot_path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::potential_fields::scene::ball_only_scene;

    #[test]
    fn zero_at_c6_either_side_of_the_shot_path_and_highest_on_it() {
        let (term, scene) = (BallCorridor::default(), ball_only_scene(0.2, 0.0));
        let at = |x: f64, y: f64| term.potential(Point2::new(x, y), &scene);
        assert!(at(1.0, 0.5).abs() < 1e-12 && at(1.0, -0.5).abs() < 1e-12);
        assert!((at(1.0, 0.0) - 0.25).abs() < 1e-12);
        assert!((at(1.0, 1.0) - 0.25).abs() < 1e-12);
        // Behind the ball the distance is to the ball, the segment's end.
        assert!((at(-0.6, 0.0) - 0.15).abs() < 1e-12);
    }
}
