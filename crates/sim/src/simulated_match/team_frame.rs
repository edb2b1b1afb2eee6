//! Each team localizes in its own field frame (+x towards the goal it attacks); the simulator and
//! the referee keep the home team's. The away team's frame is the home frame turned half a turn.

use cmpack_geometry::frames::Field;
use cmpack_geometry::{Gaussian2, Isometry2, Point2};

use crate::referee::TeamSide;

/// The transform from `side`'s field frame to the home team's (both tagged as field frames).
pub fn team_to_home(side: TeamSide) -> Isometry2<Field, Field> {
    match side {
        TeamSide::Home => Isometry2::identity(),
        TeamSide::Away => Isometry2::new(0.0, 0.0, std::f64::consts::PI),
    }
}

/// A point of `side`'s field frame in the home team's.
pub fn point_to_home(side: TeamSide, point: Point2<Field>) -> Point2<Field> {
    team_to_home(side) * point
}

/// A Gaussian of `side`'s field frame in the home team's (a half turn leaves the covariance as it is).
pub fn gaussian_to_home(side: TeamSide, gaussian: &Gaussian2<Field>) -> Gaussian2<Field> {
    Gaussian2::new(point_to_home(side, gaussian.mean), gaussian.covariance)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_away_frame_is_the_home_frame_turned_half_a_turn() {
        let away_goal = point_to_home(TeamSide::Away, Point2::new(2.2, 0.3));
        assert!(away_goal.distance(&Point2::new(-2.2, -0.3)) < 1e-12);
        assert_eq!(point_to_home(TeamSide::Home, Point2::new(1.0, 2.0)), Point2::new(1.0, 2.0));
    }
}
