//! Eq. 8, block goal: `P_block_goal = d_block_path * k7`, where the block path is the segment from
//! the ball to the centre of the own goal's line. It puts the defensive supporter between the
//! ball and its goal.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use super::PotentialScene;
use super::segment::distance_to_segment;

/// The block goal term's constant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BlockGoal {
    /// `k7`: the potential per metre away from the block path.
    pub slope: f64,
}

impl Default for BlockGoal {
    fn default() -> Self {
        Self { slope: 1.0 }
    }
}

impl BlockGoal {
    /// The term at `point`.
    pub fn potential(&self, point: Point2<FieldFrame>, scene: &PotentialScene) -> f64 {
        self.slope * distance_to_segment(point, scene.ball(), scene.own_goal_centre())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::potential_fields::scene::ball_only_scene;

    #[test]
    fn zero_on_the_segment_from_ball_to_own_goal_and_k7_per_metre_off_it() {
        let (term, scene) = (BlockGoal::default(), ball_only_scene(-0.2, 0.0));
        let at = |x: f64, y: f64| term.potential(Point2::new(x, y), &scene);
        assert_eq!(at(-1.0, 0.0), 0.0);
        assert!((at(-1.0, 0.4) - 0.4).abs() < 1e-12);
        assert!((at(0.3, 0.0) - 0.5).abs() < 1e-12);
    }
}
