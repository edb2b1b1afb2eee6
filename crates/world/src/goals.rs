//! The goals (the CMPack'02 report, section 3.3): where they stand is known, so from the pose
//! estimate the world model gives them in the robot's own frame, as a centre or as two edges.

use cmpack_field::{Field, GoalEnd};
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2};

/// The two goals' centres and edges, field frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoalPositions {
    /// Attacked goal first: its centre on the goal line, and its left and right edges (seen from the field).
    ends: [(Point2<FieldFrame>, [Point2<FieldFrame>; 2]); 2],
}

impl GoalPositions {
    /// The goals of `field`.
    pub fn new(field: &Field) -> Self {
        let end = |goal: GoalEnd| {
            let x = goal.x_sign() * field.half_length();
            let left_y = goal.x_sign() * field.goals.width / 2.0;
            (Point2::new(x, 0.0), [Point2::new(x, left_y), Point2::new(x, -left_y)])
        };
        Self { ends: [end(GoalEnd::Attacked), end(GoalEnd::Defended)] }
    }

    fn of(&self, goal: GoalEnd) -> &(Point2<FieldFrame>, [Point2<FieldFrame>; 2]) {
        match goal {
            GoalEnd::Attacked => &self.ends[0],
            GoalEnd::Defended => &self.ends[1],
        }
    }

    /// The centre of `goal` in the robot frame of a robot at `robot_to_field`.
    pub fn centre_in_robot(&self, goal: GoalEnd, robot_to_field: &Isometry2<Robot, FieldFrame>) -> Point2<Robot> {
        robot_to_field.inverse_transform(self.of(goal).0)
    }

    /// The left and right edges of `goal` (seen from the field) in the robot frame.
    pub fn edges_in_robot(&self, goal: GoalEnd, robot_to_field: &Isometry2<Robot, FieldFrame>) -> [Point2<Robot>; 2] {
        self.of(goal).1.map(|edge| robot_to_field.inverse_transform(edge))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_robot_facing_the_attacked_goal_sees_it_ahead_with_its_left_edge_on_the_left() {
        let goals = GoalPositions::new(&Field::default());
        let robot_to_field = Isometry2::new(1.2, 0.0, 0.0);
        assert!(goals.centre_in_robot(GoalEnd::Attacked, &robot_to_field).distance(&Point2::new(1.0, 0.0)) < 1e-12);
        let [left, right] = goals.edges_in_robot(GoalEnd::Attacked, &robot_to_field);
        assert!(left.y > 0.0 && right.y < 0.0);
        let facing_home = Isometry2::new(-1.2, 0.0, std::f64::consts::PI);
        let [left, right] = goals.edges_in_robot(GoalEnd::Defended, &facing_home);
        assert!(left.y > 0.0 && right.y < 0.0 && (left.x - 1.0).abs() < 1e-12);
    }
}
