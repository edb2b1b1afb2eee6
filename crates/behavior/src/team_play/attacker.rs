//! The primary attacker (the CMPack'02 report, section 4.4): near the ball it traps it between the
//! front legs, turns with it to face the opponents' goal and kicks; facing a wall, it moves the ball
//! off the wall with the head (or a side kick, towards the open field); when turning all the way
//! would hold the ball longer than the rules allow, it dribbles briefly and traps the ball again.
//! Away from the ball it walks to where the ball was last known (its own or a teammate's belief),
//! and with the ball lost it alternates between that place and the centre of the field. It does not
//! step into its own defence zone: while the ball is there, the goalie's, it waits outside.

use cmpack_config::{InvalidField, checks};
use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2, Vector2, angle_difference};
use cmpack_motion::{BodyVelocity, BuiltinScript, MotionScript, MotionStateKind};
use serde::{Deserialize, Serialize};

use crate::potential_fields::{CarpetOutline, DefenceZone};
use crate::walking::Steering;
use crate::{Decision, Look, MotionIntent};

/// The primary attacker's constants (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AttackerParameters {
    /// Walking speed to the ball, m/s (the CMPack'02 report's 200 mm/s).
    pub walk_speed: f64,
    /// The walk slows within this distance of its target, metres.
    pub slow_within: f64,
    /// Turn rate per radian of heading error, rad/s per radian.
    pub turn_gain: f64,
    /// The ball is in reach of the trap and the kicks when it lies this far ahead of the robot
    /// frame's origin, metres, ...
    pub reach: [f64; 2],
    /// ... no farther than this to either side, metres.
    pub reach_width: f64,
    /// The robot kicks (from the hold, or straight away) when it faces the goal within this, radians.
    pub kick_alignment: f64,
    /// A robot this close in angle (seen from the ball) to the line from the goal through the
    /// ball lines up behind the ball to kick it straight away; others trap it, radians.
    pub line_up_within: f64,
    /// Lining up, it first walks to this far behind the ball, metres.
    pub approach_behind: f64,
    /// Turn rate while holding the ball, rad/s.
    pub hold_turn_rate: f64,
    /// The ball is held at most this long before the kick's strike, seconds (the rules allow 3 s).
    pub hold_budget: f64,
    /// A dribble lasts this long, seconds, ...
    pub dribble_time: f64,
    /// ... at this forward speed, m/s.
    pub dribble_speed: f64,
    /// A ball this close to a wall, metres, ...
    pub wall_margin: f64,
    /// ... with the robot facing the wall (its heading this far or more off the goal's direction,
    /// radians) is moved off the wall rather than trapped.
    pub wall_facing: f64,
    /// After a trap, a ball believed farther than this from the chin was not caught, metres.
    pub missed_trap_distance: f64,
    /// With the ball lost, the robot spends this long going to its last known place, then as long
    /// going to the centre, and so on, seconds.
    pub search_period: f64,
    /// The robot's targets keep this far outside its own defence zone (its body and its pose's
    /// error must stay out of it), metres.
    pub zone_margin: f64,
}

impl Default for AttackerParameters {
    fn default() -> Self {
        Self {
            walk_speed: 0.2,
            slow_within: 0.3,
            turn_gain: 2.0,
            reach: [0.08, 0.125],
            reach_width: 0.05,
            kick_alignment: 0.5,
            line_up_within: 3.1,
            approach_behind: 0.18,
            hold_turn_rate: 2.5,
            hold_budget: 2.5,
            dribble_time: 0.8,
            dribble_speed: 0.15,
            wall_margin: 0.15,
            wall_facing: 1.2,
            missed_trap_distance: 0.3,
            search_period: 4.0,
            zone_margin: 0.4,
        }
    }
}

impl AttackerParameters {
    /// Speeds, times and distances positive, the reach in order.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        for (name, value) in [
            ("walk_speed", self.walk_speed),
            ("slow_within", self.slow_within),
            ("turn_gain", self.turn_gain),
            ("reach_width", self.reach_width),
            ("kick_alignment", self.kick_alignment),
            ("line_up_within", self.line_up_within),
            ("approach_behind", self.approach_behind),
            ("hold_turn_rate", self.hold_turn_rate),
            ("hold_budget", self.hold_budget),
            ("dribble_time", self.dribble_time),
            ("dribble_speed", self.dribble_speed),
            ("wall_margin", self.wall_margin),
            ("wall_facing", self.wall_facing),
            ("missed_trap_distance", self.missed_trap_distance),
            ("search_period", self.search_period),
        ] {
            checks::positive(&format!("{field}.{name}"), value)?;
        }
        checks::non_negative(&format!("{field}.zone_margin"), self.zone_margin)?;
        checks::ordered_pair(&format!("{field}.reach"), self.reach)
    }

    fn steering(&self) -> Steering {
        Steering { speed: self.walk_speed, slow_within: self.slow_within, turn_gain: self.turn_gain }
    }
}

/// Where the attacker is in its play with the ball.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// Going for the ball.
    Approach,
    /// The trap is playing (started at `since`).
    Trapping { since: f64, seen_playing: bool },
    /// The ball is held under the chin since `since` (the trap's catch).
    Holding { since: f64 },
    /// A kick is playing.
    Kicking { script: BuiltinScript, seen_playing: bool },
    /// Pushing the ball ahead, head up, until `until`.
    Dribbling { until: f64 },
}

/// What the attacker knows this frame.
#[derive(Debug, Clone, Copy)]
pub struct AttackerView<'a> {
    /// Match time, seconds.
    pub time: f64,
    /// Where the robot believes it is.
    pub robot_to_field: Isometry2<Robot, FieldFrame>,
    /// Where it believes the ball is, if it knows (seen lately, or from a teammate).
    pub ball: Option<Point2<FieldFrame>>,
    /// Where the ball was last believed to be, when it is not known now.
    pub last_known: Option<Point2<FieldFrame>>,
    /// What the motion system is doing.
    pub motion_state: MotionStateKind,
    /// True when the ball is the goalie's to clear (in or near the own defence zone).
    pub goalies_ball: bool,
    /// The field.
    pub field: &'a Field,
}

/// The primary attacker of one robot.
#[derive(Debug, Clone)]
pub struct Attacker {
    parameters: AttackerParameters,
    forward_kick_strike: f64,
    trap_catch: f64,
    phase: Phase,
    lost_since: Option<f64>,
}

impl Attacker {
    /// An attacker with these constants, going for the ball.
    pub fn new(parameters: AttackerParameters) -> Self {
        let strike = MotionScript::builtin(BuiltinScript::ForwardKick).strike().map_or(0.0, |strike| strike.time);
        let catch = MotionScript::builtin(BuiltinScript::Trap).catch().map_or(0.0, |catch| catch.time);
        Self { parameters, forward_kick_strike: strike, trap_catch: catch, phase: Phase::Approach, lost_since: None }
    }

    /// True while the ball is in its play: trapping, holding, kicking or dribbling (the robot
    /// does not give up the role then).
    pub fn busy(&self) -> bool {
        self.phase != Phase::Approach
    }

    /// Back to going for the ball (the role was taken away, or play stopped).
    pub fn reset(&mut self) {
        self.phase = Phase::Approach;
    }

    /// This frame's decision.
    pub fn decide(&mut self, view: &AttackerView) -> Decision {
        let playing = view.motion_state == MotionStateKind::Playing;
        match self.phase {
            Phase::Trapping { since, seen_playing } => {
                if seen_playing && !playing {
                    let caught = since + self.trap_catch;
                    self.phase = Phase::Holding { since: caught };
                    return self.hold(view, caught);
                }
                self.phase = Phase::Trapping { since, seen_playing: seen_playing || playing };
                hold(MotionIntent::Play(BuiltinScript::Trap))
            }
            Phase::Holding { since } => self.hold(view, since),
            Phase::Kicking { script, seen_playing } => {
                if seen_playing && !playing {
                    self.phase = Phase::Approach;
                    return self.approach(view);
                }
                self.phase = Phase::Kicking { script, seen_playing: seen_playing || playing };
                hold(MotionIntent::Play(script))
            }
            Phase::Dribbling { until } if view.time < until => {
                let facing = self.goal_error(view);
                let turn = facing.clamp(-1.0, 1.0) * self.parameters.turn_gain;
                look_at_ball(MotionIntent::Walk(BodyVelocity::new(self.parameters.dribble_speed, 0.0, turn)))
            }
            Phase::Approach | Phase::Dribbling { .. } => {
                self.phase = Phase::Approach;
                self.approach(view)
            }
        }
    }

    /// The heading error to the attacked goal's centre, radians.
    fn goal_error(&self, view: &AttackerView) -> f64 {
        let goal = Point2::new(view.field.half_length(), 0.0);
        let robot = view.robot_to_field;
        angle_difference((goal - robot.origin()).angle(), robot.theta())
    }

    /// Going for the ball, and what to do once it is in reach.
    fn approach(&mut self, view: &AttackerView) -> Decision {
        let Some(ball) = view.ball else {
            return self.search(view);
        };
        self.lost_since = None;
        let parameters = &self.parameters;
        let robot = view.robot_to_field;
        let zone = DefenceZone::of(view.field);
        if view.goalies_ball {
            // The goalie's ball: wait outside the zone, facing it.
            let wait = zone.keep_out(ball, parameters.zone_margin);
            let facing = angle_difference((ball - robot.origin()).angle(), robot.theta());
            return look_at_ball(parameters.steering().walk_to(robot.inverse_transform(wait), facing));
        }
        let ball_in_robot = robot.inverse_transform(ball);
        let [near, far] = parameters.reach;
        let in_reach = (near..=far).contains(&ball_in_robot.x) && ball_in_robot.y.abs() <= parameters.reach_width;
        let goal_error = self.goal_error(view);
        if in_reach {
            let script = if goal_error.abs() <= parameters.kick_alignment {
                Some(BuiltinScript::ForwardKick)
            } else {
                self.off_the_wall(view, ball)
            };
            if let Some(script) = script {
                self.phase = Phase::Kicking { script, seen_playing: false };
                return hold(MotionIntent::Play(script));
            }
            self.phase = Phase::Trapping { since: view.time, seen_playing: false };
            return hold(MotionIntent::Play(BuiltinScript::Trap));
        }
        // Already behind the ball (on the far side from the goal): line up behind it, facing the
        // goal, to kick it straight away; elsewhere straight at the ball, facing it, to trap it.
        let middle = (near + far) / 2.0;
        let goal = Point2::new(view.field.half_length(), 0.0);
        let towards_goal = (goal - ball).try_normalize(1e-9).unwrap_or(Vector2::new(1.0, 0.0));
        let from_ball = robot.origin() - ball;
        let behind = from_ball.norm() > 1e-9 && from_ball.angle_between(&(-towards_goal)) <= parameters.line_up_within;
        let (target, facing) = if behind {
            // First to a point behind the ball, then, lined up, in to it (so as not to push it
            // aside on the way round).
            let facing = angle_difference(towards_goal.angle(), robot.theta());
            let approach = ball - towards_goal * parameters.approach_behind;
            let lined_up = from_ball.angle_between(&(-towards_goal)) <= parameters.kick_alignment
                || robot.origin().distance(&approach) <= parameters.reach_width;
            let target = if lined_up { ball - towards_goal * middle } else { approach };
            (robot.inverse_transform(target), facing)
        } else {
            let offset = ball_in_robot.coords();
            let target =
                offset.try_normalize(1e-9).map_or(ball_in_robot, |direction| ball_in_robot - direction * middle);
            (target, offset.y.atan2(offset.x))
        };
        let target = zone_safe(&zone, robot, target, parameters.zone_margin);
        look_at_ball(parameters.steering().walk_to(target, facing))
    }

    /// Near a wall and facing it, the script that moves the ball off it towards the open field:
    /// the head kick (to the right) or the left side kick; `None` elsewhere.
    fn off_the_wall(&self, view: &AttackerView, ball: Point2<FieldFrame>) -> Option<BuiltinScript> {
        let outline = CarpetOutline::of(view.field);
        if outline.distance_inside(ball) > self.parameters.wall_margin
            || self.goal_error(view).abs() < self.parameters.wall_facing
        {
            return None;
        }
        let robot = view.robot_to_field;
        let right: Vector2<FieldFrame> = Vector2::new(robot.theta().sin(), -robot.theta().cos());
        let to_open_field = Point2::new(0.0, 0.0) - ball;
        Some(if right.dot(&to_open_field) >= 0.0 { BuiltinScript::HeadKick } else { BuiltinScript::SideKickLeft })
    }

    /// Holding the ball since `since`: turn towards the goal, kick when facing it; dribble when the
    /// turn would outlast the hold budget; go for the ball again if it was not caught.
    fn hold(&mut self, view: &AttackerView, since: f64) -> Decision {
        let parameters = self.parameters;
        let robot = view.robot_to_field;
        let chin = robot * Point2::new((parameters.reach[0] + parameters.reach[1]) / 2.0, 0.0);
        if view.ball.is_none_or(|ball| ball.distance(&chin) > parameters.missed_trap_distance) {
            self.phase = Phase::Approach;
            return self.approach(view);
        }
        let error = self.goal_error(view);
        if error.abs() <= parameters.kick_alignment {
            self.phase = Phase::Kicking { script: BuiltinScript::ForwardKick, seen_playing: false };
            return hold(MotionIntent::Play(BuiltinScript::ForwardKick));
        }
        let finished_at = view.time + error.abs() / parameters.hold_turn_rate + self.forward_kick_strike;
        if finished_at - since > parameters.hold_budget {
            self.phase = Phase::Dribbling { until: view.time + parameters.dribble_time };
            return self.decide(view);
        }
        let turn = (parameters.turn_gain * error).clamp(-parameters.hold_turn_rate, parameters.hold_turn_rate);
        hold(MotionIntent::Walk(BodyVelocity::new(0.0, 0.0, turn)))
    }

    /// With the ball lost: to its last known place (if any), then to the centre, by turns.
    fn search(&mut self, view: &AttackerView) -> Decision {
        let lost_since = *self.lost_since.get_or_insert(view.time);
        let turn = ((view.time - lost_since) / self.parameters.search_period) as u64;
        let target = match view.last_known {
            Some(place) if turn.is_multiple_of(2) => place,
            _ => Point2::origin(),
        };
        let robot = view.robot_to_field;
        let target_in_robot = robot.inverse_transform(target);
        let facing = target_in_robot.y.atan2(target_in_robot.x.max(1e-3));
        let motion = if target_in_robot.coords().norm() < self.parameters.slow_within {
            MotionIntent::Walk(BodyVelocity::new(0.0, 0.0, self.parameters.hold_turn_rate / 2.0))
        } else {
            self.parameters.steering().walk_to(target_in_robot, facing)
        };
        Decision { motion, look: Look::SearchBall }
    }
}

/// A walk target moved out of the own defence zone, robot frame.
fn zone_safe(
    zone: &DefenceZone,
    robot: Isometry2<Robot, FieldFrame>,
    target: Point2<Robot>,
    margin: f64,
) -> Point2<Robot> {
    robot.inverse_transform(zone.keep_out(robot * target, margin))
}

/// A decision with the head pressed down (trapping, holding, kicking from the hold).
fn hold(motion: MotionIntent) -> Decision {
    Decision { motion, look: Look::Hold }
}

/// A decision looking at the ball, or low round the robot for it when it was not seen lately (not
/// the landmark scan, which the attacker, going for the ball, can least afford).
fn look_at_ball(motion: MotionIntent) -> Decision {
    Decision { motion, look: Look::SearchBall }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn view(field: &Field, time: f64, robot: (f64, f64, f64), ball: Option<(f64, f64)>) -> AttackerView<'_> {
        AttackerView {
            time,
            robot_to_field: Isometry2::new(robot.0, robot.1, robot.2),
            ball: ball.map(|(x, y)| Point2::new(x, y)),
            last_known: ball.map(|(x, y)| Point2::new(x, y)),
            motion_state: MotionStateKind::Walking,
            goalies_ball: false,
            field,
        }
    }

    #[test]
    fn in_reach_it_kicks_when_facing_the_goal_and_traps_otherwise() {
        let field = Field::default();
        let mut attacker = Attacker::new(AttackerParameters::default());
        let kick = attacker.decide(&view(&field, 0.0, (0.0, 0.0, 0.0), Some((0.1, 0.0))));
        assert_eq!(kick.motion, MotionIntent::Play(BuiltinScript::ForwardKick));
        let mut attacker = Attacker::new(AttackerParameters::default());
        let trap = attacker.decide(&view(&field, 0.0, (0.0, 0.0, 1.5), Some((0.0, 0.1))));
        assert_eq!(trap, Decision { motion: MotionIntent::Play(BuiltinScript::Trap), look: Look::Hold });
        assert!(attacker.busy());
    }

    #[test]
    fn holding_it_turns_to_the_goal_and_dribbles_when_the_turn_would_outlast_the_hold() {
        let field = Field::default();
        let mut attacker = Attacker::new(AttackerParameters::default());
        let facing_up = (0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let chin = Some((0.0, 0.1));
        attacker.decide(&view(&field, 0.0, facing_up, chin));
        let playing = AttackerView { motion_state: MotionStateKind::Playing, ..view(&field, 0.1, facing_up, chin) };
        attacker.decide(&playing);
        let turning = attacker.decide(&view(&field, 0.8, facing_up, chin));
        let MotionIntent::Walk(turn) = turning.motion else { panic!("it turns with the ball") };
        assert!(turn.turn < 0.0 && turning.look == Look::Hold, "{turning:?}");
        // Held for 2.2 s, a quarter turn more would hold it too long: it lets go and dribbles.
        let late = attacker.decide(&view(&field, 2.4, facing_up, chin));
        let MotionIntent::Walk(dribble) = late.motion else { panic!("it dribbles") };
        assert!(dribble.forward > 0.0 && late.look == Look::SearchBall, "{late:?}");
    }

    #[test]
    fn it_waits_outside_the_zone_for_the_goalies_ball_and_searches_for_a_lost_one() {
        let field = Field::default();
        let mut attacker = Attacker::new(AttackerParameters::default());
        let near_zone = (-1.45, 0.0, std::f64::consts::PI);
        let goalies = AttackerView { goalies_ball: true, ..view(&field, 0.0, near_zone, Some((-2.0, 0.0))) };
        let MotionIntent::Walk(wait) = attacker.decide(&goalies).motion else { panic!("it walks") };
        assert!(wait.forward <= 0.0, "facing its goal, it backs off rather than walk on into the zone: {wait:?}");
        let lost = AttackerView { ball: None, ..view(&field, 0.0, (1.0, 1.0, 0.0), Some((1.5, 1.0))) };
        assert_eq!(attacker.decide(&lost).look, Look::SearchBall);
    }
}
