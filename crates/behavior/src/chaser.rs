//! The baseline team, `chasers`: every field player walks to the ball and kicks it towards the
//! opponents' goal; the goalie keeps to its goal line between the ball and the goal centre, and
//! clears a ball that comes close. It is what the CMPack team play is measured against.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use cmpack_field::GoalEnd;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Point2, Vector2, angle_difference};
use cmpack_motion::{BodyVelocity, BuiltinScript};
use serde::{Deserialize, Serialize};

use crate::walking::Steering;
use crate::{Behaviour, Decision, GameState, Look, MotionIntent, Role, Situation};

/// The chasers' constants (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ChaserParameters {
    /// The point the robot walks to lies this far behind the ball on the line from the goal, metres.
    pub approach_behind: f64,
    /// The ball can be kicked when it lies this far ahead of the robot frame's origin, metres, ...
    pub kick_reach: [f64; 2],
    /// ... no farther than this to either side, metres ...
    pub kick_width: f64,
    /// ... and the robot faces the goal within this angle, radians.
    pub kick_alignment: f64,
    /// Speed towards the approach point, m/s, and how it slows within `slow_within` of it.
    pub walk_speed: f64,
    /// See `walk_speed`, metres.
    pub slow_within: f64,
    /// Turn rate per radian of heading error, rad/s per radian.
    pub turn_gain: f64,
    /// With no ball known, the robot turns on the spot at this rate, rad/s, to look for it.
    pub search_turn: f64,
    /// The goalie keeps this far in front of its goal line, metres.
    pub goalie_line: f64,
    /// The goalie goes for a ball within this distance of it, metres.
    pub goalie_clear_within: f64,
}

impl Default for ChaserParameters {
    fn default() -> Self {
        Self {
            approach_behind: 0.15,
            kick_reach: [0.08, 0.125],
            kick_width: 0.05,
            kick_alignment: 0.35,
            walk_speed: 0.2,
            slow_within: 0.3,
            turn_gain: 2.0,
            search_turn: 0.6,
            goalie_line: 0.15,
            goalie_clear_within: 0.5,
        }
    }
}

impl ChaserParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, |parameters: &Self| parameters.validate(""))
    }

    /// Lengths, speeds and gains positive, the reach in order.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        for (name, value) in [
            ("approach_behind", self.approach_behind),
            ("kick_width", self.kick_width),
            ("kick_alignment", self.kick_alignment),
            ("walk_speed", self.walk_speed),
            ("slow_within", self.slow_within),
            ("turn_gain", self.turn_gain),
            ("goalie_clear_within", self.goalie_clear_within),
        ] {
            checks::positive(&format!("{field}.{name}"), value)?;
        }
        checks::non_negative(&format!("{field}.search_turn"), self.search_turn)?;
        checks::non_negative(&format!("{field}.goalie_line"), self.goalie_line)?;
        checks::ordered_pair(&format!("{field}.kick_reach"), self.kick_reach)
    }
}

/// The chaser behaviour of one robot.
#[derive(Debug, Clone, PartialEq)]
pub struct Chaser {
    parameters: ChaserParameters,
    role: &'static str,
    goalie: bool,
}

impl Chaser {
    /// A chaser with these constants.
    pub fn new(parameters: ChaserParameters) -> Self {
        Self { parameters, role: "waiting", goalie: false }
    }

    /// Walks towards `target` (robot frame), turning to face `facing` (radians, robot frame).
    fn walk_to(&self, target: Point2<Robot>, facing: f64) -> MotionIntent {
        let parameters = &self.parameters;
        let steering = Steering {
            speed: parameters.walk_speed,
            slow_within: parameters.slow_within,
            turn_gain: parameters.turn_gain,
        };
        steering.walk_to(target, facing)
    }

    /// A field player's play: behind the ball, facing the goal, kick when it is in reach.
    fn chase(&self, situation: &Situation, ball_in_field: Point2<FieldFrame>) -> MotionIntent {
        let robot_to_field = situation.robot.robot_to_field();
        let goal = Point2::new(GoalEnd::Attacked.x_sign() * situation.field.half_length(), 0.0);
        let towards_goal = (goal - ball_in_field).try_normalize(1e-9).unwrap_or(Vector2::new(1.0, 0.0));
        let approach = ball_in_field - towards_goal * self.parameters.approach_behind;
        let facing = angle_difference(towards_goal.angle(), robot_to_field.theta());
        let ball = robot_to_field.inverse_transform(ball_in_field);
        let [near, far] = self.parameters.kick_reach;
        let in_reach = (near..=far).contains(&ball.x) && ball.y.abs() <= self.parameters.kick_width;
        if in_reach && facing.abs() <= self.parameters.kick_alignment {
            return MotionIntent::Play(BuiltinScript::ForwardKick);
        }
        // Close to the ball, walk straight at it; farther, to the point behind it.
        let target = if ball.coords().norm() < self.parameters.approach_behind * 1.5
            && facing.abs() <= self.parameters.kick_alignment
        {
            Point2::new(ball.x - near, ball.y)
        } else {
            robot_to_field.inverse_transform(approach)
        };
        self.walk_to(target, facing)
    }

    /// The goalie's play: on its line, between the ball and the goal centre; a near ball is cleared.
    fn keep_goal(&self, situation: &Situation, ball_in_field: Option<Point2<FieldFrame>>) -> MotionIntent {
        let robot_to_field = situation.robot.robot_to_field();
        let field = situation.field;
        if let Some(ball) = ball_in_field
            && ball.distance(&robot_to_field.origin()) <= self.parameters.goalie_clear_within
        {
            return self.chase(situation, ball);
        }
        let line_x = -field.half_length() + self.parameters.goalie_line;
        let half_goal = field.goals.width / 2.0;
        let y = ball_in_field.map_or(0.0, |ball| ball.y.clamp(-half_goal, half_goal));
        let target = robot_to_field.inverse_transform(Point2::new(line_x, y));
        self.walk_to(target, angle_difference(0.0, robot_to_field.theta()))
    }
}

impl Behaviour for Chaser {
    fn decide(&mut self, situation: &Situation) -> Decision {
        let ball = situation.world.ball.belief().map(|belief| belief.position.mean);
        self.goalie = situation.identity.goalie;
        if situation.penalised || situation.game_state != GameState::Playing {
            self.role = if situation.penalised { "penalised" } else { "waiting" };
            // Placed for the kick-off, it looks for the ball; before, it looks round to localize.
            let look = if situation.game_state == GameState::Set { Look::Ball } else { Look::Scan };
            return Decision {
                motion: MotionIntent::Stand,
                look: if ball.is_none() && look == Look::Ball { Look::SearchBall } else { look },
            };
        }
        let (role, motion) = match (situation.identity.goalie, ball) {
            (true, ball) => ("goalie", self.keep_goal(situation, ball)),
            (false, Some(ball)) => ("chasing", self.chase(situation, ball)),
            (false, None) => {
                ("searching", MotionIntent::Walk(BodyVelocity::new(0.0, 0.0, self.parameters.search_turn)))
            }
        };
        self.role = role;
        Decision { motion, look: if ball.is_some() { Look::Ball } else { Look::SearchBall } }
    }

    fn role(&self) -> &'static str {
        self.role
    }

    /// The goalie is the goalie; every field player chases the ball, as a primary attacker would.
    fn team_role(&self) -> Role {
        if self.goalie { Role::Goalie } else { Role::PrimaryAttacker }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_field::Field;
    use cmpack_geometry::Gaussian2;
    use cmpack_localization::PoseEstimate;
    use cmpack_motion::MotionStateKind;
    use cmpack_world::{RadialModel, RadialParameters, WorldModel, WorldParameters};

    fn world_with_ball(field: &Field, robot: &PoseEstimate, ball_in_field: Option<Point2<FieldFrame>>) -> WorldModel {
        let radial = RadialModel::new(RadialParameters::default()).unwrap();
        let mut world = WorldModel::new(field, WorldParameters::default(), radial, 0.0);
        let ball = ball_in_field.map(|ball| robot.robot_to_field().inverse_transform(ball));
        world.update(0.0, *robot, ball, &[]);
        world
    }

    fn decide(goalie: bool, state: GameState, robot: (f64, f64, f64), ball: Option<(f64, f64)>) -> Decision {
        decide_with_role(goalie, state, robot, ball).0
    }

    /// The decision and the role the chaser gives after it.
    fn decide_with_role(
        goalie: bool,
        state: GameState,
        robot: (f64, f64, f64),
        ball: Option<(f64, f64)>,
    ) -> (Decision, &'static str) {
        let field = Field::default();
        let robot = PoseEstimate {
            position: Gaussian2::isotropic(Point2::new(robot.0, robot.1), 0.02),
            heading: robot.2,
            heading_variance: 1e-4,
        };
        let world = world_with_ball(&field, &robot, ball.map(|(x, y)| Point2::new(x, y)));
        let situation = Situation {
            time: 0.0,
            identity: crate::PlayerIdentity { team: 1, player: if goalie { 1 } else { 2 }, goalie },
            teammates: &crate::HeardTeammates::default(),
            own_packet: None,
            game_state: state,
            penalised: false,
            robot: &robot,
            world: &world,
            field: &field,
            motion_state: MotionStateKind::Walking,
        };
        let mut chaser = Chaser::new(ChaserParameters::default());
        (chaser.decide(&situation), chaser.role())
    }

    #[test]
    fn the_shipped_file_holds_the_defaults() {
        let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/agent/chasers.toml");
        assert_eq!(ChaserParameters::from_toml_file(&shipped).unwrap(), ChaserParameters::default());
    }

    #[test]
    fn the_role_says_what_the_chaser_does() {
        let role = |goalie, state, ball| decide_with_role(goalie, state, (0.0, 0.0, 0.0), ball).1;
        assert_eq!(role(false, GameState::Playing, Some((0.5, 0.0))), "chasing");
        assert_eq!(role(false, GameState::Playing, None), "searching");
        assert_eq!(role(true, GameState::Playing, None), "goalie");
        assert_eq!(role(false, GameState::Set, Some((0.5, 0.0))), "waiting");
    }

    #[test]
    fn a_field_player_kicks_a_ball_in_reach_when_facing_the_goal_and_otherwise_goes_behind_it() {
        let kick = decide(false, GameState::Playing, (0.0, 0.0, 0.0), Some((0.12, 0.0)));
        assert_eq!(kick.motion, MotionIntent::Play(BuiltinScript::ForwardKick));
        let MotionIntent::Walk(towards) = decide(false, GameState::Playing, (-1.0, 0.5, 0.0), Some((0.5, 0.0))).motion
        else {
            panic!("a far ball is walked to")
        };
        assert!(towards.forward > 0.1 && towards.sideways < 0.0, "{towards:?}");
        let MotionIntent::Walk(around) = decide(false, GameState::Playing, (0.0, 0.0, 3.0), Some((0.12, 0.0))).motion
        else {
            panic!("facing away, it does not kick")
        };
        assert!(around.turn.abs() > 1.0, "{around:?}");
    }

    #[test]
    fn nothing_moves_outside_play_and_without_a_ball_a_field_player_turns_to_look() {
        assert_eq!(decide(false, GameState::Ready, (0.0, 0.0, 0.0), Some((0.12, 0.0))).motion, MotionIntent::Stand);
        let MotionIntent::Walk(search) = decide(false, GameState::Playing, (0.0, 0.0, 0.0), None).motion else {
            panic!("it searches")
        };
        assert!(search.turn > 0.0 && search.forward == 0.0);
    }

    #[test]
    fn the_goalie_keeps_between_ball_and_goal_on_its_line_and_clears_a_near_ball() {
        let field = Field::default();
        let line_x = -field.half_length() + ChaserParameters::default().goalie_line;
        let MotionIntent::Walk(step) = decide(true, GameState::Playing, (line_x, 0.0, 0.0), Some((0.0, 1.0))).motion
        else {
            panic!("the goalie moves along its line")
        };
        assert!(step.sideways > 0.0 && step.forward.abs() < 0.05, "{step:?}");
        let near = decide(true, GameState::Playing, (line_x, 0.0, 0.0), Some((line_x + 0.12, 0.0)));
        assert_eq!(near.motion, MotionIntent::Play(BuiltinScript::ForwardKick));
    }
}
