//! The goalie (the CMPack'02 report, section 4): it never plays another role, stays in its
//! defence zone (the only robot allowed there), guarding the goal on the line from the goal's centre
//! to the ball, and clears a ball that comes into the zone by kicking it away from the goal.

use cmpack_config::{InvalidField, checks};
use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2, Vector2, angle_difference};
use cmpack_motion::{BuiltinScript, MotionStateKind};
use serde::{Deserialize, Serialize};

use crate::potential_fields::DefenceZone;
use crate::walking::Steering;
use crate::{Decision, Look, MotionIntent};

/// The goalie's constants (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GoalieParameters {
    /// Walking speed, m/s.
    pub walk_speed: f64,
    /// The walk slows within this distance of its target, metres.
    pub slow_within: f64,
    /// Turn rate per radian of heading error, rad/s per radian.
    pub turn_gain: f64,
    /// Guarding, it stands this far from its goal's centre towards the ball, metres.
    pub guard_distance: f64,
    /// It clears a ball that is in its zone or this close outside it, metres.
    pub clear_beyond_zone: f64,
    /// Clearing, it walks to this far behind the ball (on the side of its goal), metres.
    pub approach_behind: f64,
    /// The ball is in reach of a kick when it lies this far ahead of the robot frame's origin, metres, ...
    pub reach: [f64; 2],
    /// ... no farther than this to either side, metres.
    pub reach_width: f64,
    /// It kicks when it faces away from its goal within this angle, radians.
    pub kick_alignment: f64,
    /// Its targets lie this far inside its zone, metres.
    pub zone_margin: f64,
}

impl Default for GoalieParameters {
    fn default() -> Self {
        Self {
            walk_speed: 0.2,
            slow_within: 0.2,
            turn_gain: 2.0,
            guard_distance: 0.3,
            clear_beyond_zone: 0.35,
            approach_behind: 0.15,
            reach: [0.08, 0.125],
            reach_width: 0.05,
            kick_alignment: 0.8,
            zone_margin: 0.02,
        }
    }
}

impl GoalieParameters {
    /// Speeds and distances positive, the margins zero or more, the reach in order.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        for (name, value) in [
            ("walk_speed", self.walk_speed),
            ("slow_within", self.slow_within),
            ("turn_gain", self.turn_gain),
            ("guard_distance", self.guard_distance),
            ("approach_behind", self.approach_behind),
            ("reach_width", self.reach_width),
            ("kick_alignment", self.kick_alignment),
        ] {
            checks::positive(&format!("{field}.{name}"), value)?;
        }
        checks::non_negative(&format!("{field}.clear_beyond_zone"), self.clear_beyond_zone)?;
        checks::non_negative(&format!("{field}.zone_margin"), self.zone_margin)?;
        checks::ordered_pair(&format!("{field}.reach"), self.reach)
    }
}

/// The goalie of one robot.
#[derive(Debug, Clone, PartialEq)]
pub struct Goalie {
    parameters: GoalieParameters,
    clearing: bool,
}

impl Goalie {
    /// A goalie with these constants.
    pub fn new(parameters: GoalieParameters) -> Self {
        Self { parameters, clearing: false }
    }

    /// True while it goes for the ball to clear it.
    pub fn clearing(&self) -> bool {
        self.clearing
    }

    /// True when the goalie of `field` clears a ball at `ball` (own team's field frame).
    pub fn clears(&self, field: &Field, ball: Point2<FieldFrame>) -> bool {
        DefenceZone::of(field).distance_outside(ball) <= self.parameters.clear_beyond_zone
    }

    /// This frame's decision, with the robot at `robot_to_field` and the ball at `ball` if known.
    pub fn decide(
        &mut self,
        field: &Field,
        robot_to_field: Isometry2<Robot, FieldFrame>,
        ball: Option<Point2<FieldFrame>>,
        motion_state: MotionStateKind,
    ) -> Decision {
        let parameters = &self.parameters;
        let zone = DefenceZone::of(field);
        let goal = Point2::new(-field.half_length(), 0.0);
        let steering = Steering {
            speed: parameters.walk_speed,
            slow_within: parameters.slow_within,
            turn_gain: parameters.turn_gain,
        };
        let look = if ball.is_some() { Look::Ball } else { Look::SearchBall };
        self.clearing = ball.is_some_and(|ball| self.clears(field, ball));
        if motion_state == MotionStateKind::Playing {
            return Decision { motion: MotionIntent::Stand, look };
        }
        let Some(ball) = ball else {
            let guard = zone.keep_in(goal + Vector2::new(parameters.guard_distance, 0.0), parameters.zone_margin);
            let facing = angle_difference(0.0, robot_to_field.theta());
            return Decision { motion: steering.walk_to(robot_to_field.inverse_transform(guard), facing), look };
        };
        let away = (ball - goal).try_normalize(1e-9).unwrap_or(Vector2::new(1.0, 0.0));
        if self.clearing {
            let ball_in_robot = robot_to_field.inverse_transform(ball);
            let [near, far] = parameters.reach;
            let facing = angle_difference(away.angle(), robot_to_field.theta());
            if (near..=far).contains(&ball_in_robot.x)
                && ball_in_robot.y.abs() <= parameters.reach_width
                && facing.abs() <= parameters.kick_alignment
            {
                return Decision { motion: MotionIntent::Play(BuiltinScript::ForwardKick), look };
            }
            let behind = ball - away * parameters.approach_behind;
            let target = if ball_in_robot.coords().norm() < parameters.approach_behind * 1.5
                && facing.abs() <= parameters.kick_alignment
            {
                Point2::new(ball_in_robot.x - near, ball_in_robot.y)
            } else {
                robot_to_field.inverse_transform(behind)
            };
            return Decision { motion: steering.walk_to(target, facing), look };
        }
        let guard = zone.keep_in(goal + away * parameters.guard_distance, parameters.zone_margin);
        let facing = angle_difference((ball - robot_to_field.origin()).angle(), robot_to_field.theta());
        Decision { motion: steering.walk_to(robot_to_field.inverse_transform(guard), facing), look }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decide(robot: (f64, f64, f64), ball: Option<(f64, f64)>) -> (Decision, bool) {
        let mut goalie = Goalie::new(GoalieParameters::default());
        let robot = Isometry2::new(robot.0, robot.1, robot.2);
        let ball = ball.map(|(x, y)| Point2::new(x, y));
        let decision = goalie.decide(&Field::default(), robot, ball, MotionStateKind::Walking);
        (decision, goalie.clearing())
    }

    #[test]
    fn it_guards_between_the_ball_and_its_goal_and_clears_a_ball_in_its_zone() {
        let (guard, clearing) = decide((-1.9, 0.0, 0.0), Some((0.0, 1.0)));
        let MotionIntent::Walk(step) = guard.motion else { panic!("it walks to guard") };
        assert!(!clearing && step.sideways > 0.0, "towards the ball's side: {step:?}");
        let (clear, clearing) = decide((-1.9, 0.0, 0.0), Some((-1.8, 0.0)));
        assert!(clearing);
        assert_eq!(clear.motion, MotionIntent::Play(BuiltinScript::ForwardKick), "the ball is in reach");
        let (_, far) = decide((-2.0, 0.0, 0.0), Some((-1.0, 0.0)));
        assert!(!far, "a ball far from the zone is the field players'");
    }
}
