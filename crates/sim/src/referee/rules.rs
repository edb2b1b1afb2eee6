//! The rules the referee watches while the game is on, each a small check: a goal, a field player
//! in its own penalty area, a ball that no longer moves.

use cmpack_field::{Field, GoalEnd};
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;

use crate::referee::TeamSide;

/// The team that scored, when the ball is inside a goal (over the goal line between the posts).
pub fn scoring_team(field: &Field, ball: Point2<FieldFrame>) -> Option<TeamSide> {
    field.goal_containing(ball.x, ball.y).map(|goal| match goal {
        GoalEnd::Attacked => TeamSide::Home,
        GoalEnd::Defended => TeamSide::Away,
    })
}

/// True when a robot of `side` at `position` stands inside its own penalty area.
pub fn in_own_penalty_area(field: &Field, side: TeamSide, position: Point2<FieldFrame>) -> bool {
    let from_own_goal_line = field.half_length() + side.attack_sign() * position.x;
    from_own_goal_line <= field.lines.penalty_area_depth && position.y.abs() <= field.lines.penalty_area_width / 2.0
}

/// Watches whether the ball still moves: it is stuck when it stayed within a distance of where it
/// was for a time.
#[derive(Debug, Clone, PartialEq)]
pub struct StuckBallWatch {
    anchor: Point2<FieldFrame>,
    since: f64,
}

impl StuckBallWatch {
    /// Watching a ball at `ball` from `now`.
    pub fn new(ball: Point2<FieldFrame>, now: f64) -> Self {
        Self { anchor: ball, since: now }
    }

    /// True when the ball at `ball` has stayed within `distance` of where it was for `time` seconds.
    pub fn stuck(&mut self, ball: Point2<FieldFrame>, now: f64, distance: f64, time: f64) -> bool {
        if ball.distance(&self.anchor) > distance {
            *self = Self::new(ball, now);
        }
        now - self.since >= time
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn goals_penalty_areas_and_a_stuck_ball() {
        let field = Field::default();
        assert_eq!(scoring_team(&field, Point2::new(2.3, 0.1)), Some(TeamSide::Home));
        assert_eq!(scoring_team(&field, Point2::new(-2.25, -0.2)), Some(TeamSide::Away));
        assert_eq!(scoring_team(&field, Point2::new(2.1, 0.1)), None);
        assert!(in_own_penalty_area(&field, TeamSide::Home, Point2::new(-1.9, 0.3)));
        assert!(!in_own_penalty_area(&field, TeamSide::Home, Point2::new(1.9, 0.3)), "the other end");
        assert!(in_own_penalty_area(&field, TeamSide::Away, Point2::new(1.9, -0.4)));
        assert!(!in_own_penalty_area(&field, TeamSide::Away, Point2::new(1.9, -0.6)), "beside it");
        let mut watch = StuckBallWatch::new(Point2::new(0.0, 0.0), 0.0);
        assert!(!watch.stuck(Point2::new(0.01, 0.0), 9.9, 0.05, 10.0));
        assert!(watch.stuck(Point2::new(0.02, 0.0), 10.0, 0.05, 10.0));
        assert!(!watch.stuck(Point2::new(0.2, 0.0), 10.1, 0.05, 10.0), "it moved: the watch starts again");
    }
}
