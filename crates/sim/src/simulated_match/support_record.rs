//! A supporter's plan as the record keeps it: the role, what its potential field was made of
//! (the ball, the primary attacker and the other teammates where the supporter took them to be)
//! and the target it walks to, all in the home team's field frame, so that a viewer can draw the
//! field the robot followed from the live code.

use cmpack_behavior::team_play::{SupportPlan, SupportScene};
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use crate::referee::TeamSide;
use crate::simulated_match::{point_to_home, recorded_length};

/// A supporter's plan, home frame, metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SupportRecord {
    /// The supporter role whose field it is (`offensive`, `defensive`).
    pub role: String,
    /// The ball: x, y.
    pub ball: [f64; 2],
    /// The primary attacker, if a teammate played it: x, y.
    pub attacker: Option<[f64; 2]>,
    /// The other teammates: x, y each.
    pub teammates: Vec<[f64; 2]>,
    /// Where the plan leads: x, y.
    pub target: [f64; 2],
}

/// A point of `side`'s field frame as the record keeps it, in the home frame.
fn recorded_point(side: TeamSide, point: Point2<FieldFrame>) -> [f64; 2] {
    let home = point_to_home(side, point);
    [home.x, home.y].map(recorded_length)
}

impl SupportRecord {
    /// The record of `plan`, made by a robot of `side` (in its own team's frame).
    pub fn of_plan(side: TeamSide, plan: &SupportPlan) -> Self {
        let scene = &plan.scene;
        Self {
            role: plan.role.name().to_owned(),
            ball: recorded_point(side, scene.ball),
            attacker: scene.attacker.map(|attacker| recorded_point(side, attacker)),
            teammates: scene.teammates.iter().map(|&teammate| recorded_point(side, teammate)).collect(),
            target: recorded_point(side, plan.target),
        }
    }

    /// The scene the plan was made over, back in `side`'s own field frame (where its potential
    /// field is defined).
    pub fn scene_of(&self, side: TeamSide) -> SupportScene {
        let to_side = |[x, y]: [f64; 2]| point_to_home(side, Point2::new(x, y));
        SupportScene {
            ball: to_side(self.ball),
            attacker: self.attacker.map(to_side),
            teammates: self.teammates.iter().copied().map(to_side).collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_behavior::potential_fields::SupporterRole;

    #[test]
    fn a_plan_is_kept_in_the_home_frame_and_its_scene_comes_back() {
        let scene = SupportScene {
            ball: Point2::new(0.5, -0.25),
            attacker: Some(Point2::new(0.4, -0.2)),
            teammates: vec![Point2::new(-2.0, 0.0)],
        };
        let plan = SupportPlan {
            role: SupporterRole::Defensive,
            scene: scene.clone(),
            target: Point2::new(-1.0, 0.3),
            planned_at: 4.0,
        };
        let away = SupportRecord::of_plan(TeamSide::Away, &plan);
        assert_eq!(away.role, "defensive");
        assert_eq!(away.ball, [-0.5, 0.25]);
        assert_eq!(away.attacker, Some([-0.4, 0.2]));
        assert_eq!(away.teammates, vec![[2.0, 0.0]]);
        assert_eq!(away.target, [1.0, -0.3]);
        let back = away.scene_of(TeamSide::Away);
        assert!(back.ball.distance(&scene.ball) < 1e-12 && back.teammates[0].distance(&scene.teammates[0]) < 1e-12);
        let home = SupportRecord::of_plan(TeamSide::Home, &plan);
        assert_eq!(home.ball, [0.5, -0.25]);
        assert_eq!(home.scene_of(TeamSide::Home), scene);
    }
}
