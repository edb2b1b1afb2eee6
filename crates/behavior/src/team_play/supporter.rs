//! The supporters (the CMPack'02 report, section 4.3): each overlays its role's potential field on
//! the field (the ball, the primary attacker and the other teammates where they say they are) and
//! walks down it to a local minimum, facing the ball. The descent is planned again a few times a
//! second, not every motion frame.

use cmpack_config::{InvalidField, checks};
use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2, angle_difference};
use cmpack_motion::BodyVelocity;
use serde::{Deserialize, Serialize};

use crate::potential_fields::{DefenceZone, PotentialParameters, PotentialScene, SupporterPotential, SupporterRole};
use crate::walking::Steering;
use crate::{Decision, Look, MotionIntent};

/// The supporters' constants (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SupporterParameters {
    /// Walking speed, m/s.
    pub walk_speed: f64,
    /// The walk slows within this distance of its target, metres.
    pub slow_within: f64,
    /// Turn rate per radian of heading error, rad/s per radian.
    pub turn_gain: f64,
    /// The descent is planned again this often, seconds.
    pub replan_interval: f64,
    /// Within this distance of the minimum the robot only turns to the ball, metres.
    pub arrived_within: f64,
    /// A minimum closer than this to the own defence zone (or in it) is moved out to this
    /// distance, so that the robot's body, and its pose's error, stay out of the zone, metres.
    pub zone_margin: f64,
    /// A supporter with the ball this close plays it as the attacker would, keeping its role
    /// (0: never), metres.
    pub recover_within: f64,
}

impl Default for SupporterParameters {
    fn default() -> Self {
        Self {
            walk_speed: 0.2,
            slow_within: 0.3,
            turn_gain: 2.0,
            replan_interval: 0.25,
            arrived_within: 0.08,
            zone_margin: 0.4,
            recover_within: 0.4,
        }
    }
}

impl SupporterParameters {
    /// Every value positive.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        for (name, value) in [
            ("walk_speed", self.walk_speed),
            ("slow_within", self.slow_within),
            ("turn_gain", self.turn_gain),
            ("replan_interval", self.replan_interval),
            ("arrived_within", self.arrived_within),
        ] {
            checks::positive(&format!("{field}.{name}"), value)?;
        }
        checks::non_negative(&format!("{field}.zone_margin"), self.zone_margin)?;
        checks::non_negative(&format!("{field}.recover_within"), self.recover_within)
    }
}

/// Where everything a supporter's field is made of is, own team's field frame.
#[derive(Debug, Clone, PartialEq)]
pub struct SupportScene {
    /// The ball.
    pub ball: Point2<FieldFrame>,
    /// The primary attacker, if a teammate plays it.
    pub attacker: Option<Point2<FieldFrame>>,
    /// The other teammates (the goalie among them).
    pub teammates: Vec<Point2<FieldFrame>>,
}

/// A supporter's last plan: the field it was made over and where it leads.
#[derive(Debug, Clone, PartialEq)]
pub struct SupportPlan {
    /// The role whose field it is.
    pub role: SupporterRole,
    /// What the field was made of.
    pub scene: SupportScene,
    /// Where the robot walks: the field's local minimum, kept out of the defence zone.
    pub target: Point2<FieldFrame>,
    /// When it was made, seconds.
    pub planned_at: f64,
}

impl SupportScene {
    /// The scene as the potential field is computed over it: every point brought onto `field`'s
    /// carpet (a belief may stray off it).
    pub fn placed_on(&self, field: &Field) -> PotentialScene {
        let on_carpet = |point| onto_carpet(field, point);
        let teammates = self.teammates.iter().copied().map(on_carpet).collect();
        PotentialScene::new(field, on_carpet(self.ball), self.attacker.map(on_carpet), teammates)
            .expect("every point was moved onto the carpet")
    }
}

/// One robot's supporter play.
#[derive(Debug, Clone, PartialEq)]
pub struct Supporter {
    parameters: SupporterParameters,
    plan: Option<SupportPlan>,
}

impl Supporter {
    /// A supporter with these constants.
    pub fn new(parameters: SupporterParameters) -> Self {
        Self { parameters, plan: None }
    }

    /// Where it is going: the local minimum of its last plan (kept out of the defence zone).
    pub fn target(&self) -> Option<Point2<FieldFrame>> {
        self.plan.as_ref().map(|plan| plan.target)
    }

    /// Its last plan, if it has one.
    pub fn last_plan(&self) -> Option<&SupportPlan> {
        self.plan.as_ref()
    }

    /// Forgets the plan (the role changed hands or play stopped).
    pub fn reset(&mut self) {
        self.plan = None;
    }

    /// The minimum of `role`'s field over `scene` that the robot at `robot` walks down to.
    pub fn plan(
        field: &Field,
        role: SupporterRole,
        potential: &PotentialParameters,
        scene: &SupportScene,
        robot: Point2<FieldFrame>,
    ) -> Point2<FieldFrame> {
        let placed = scene.placed_on(field);
        SupporterPotential { role, parameters: potential, scene: &placed }
            .descend_from(onto_carpet(field, robot))
            .end_point()
    }

    /// This frame's decision for `role` at `time`.
    pub fn decide(
        &mut self,
        time: f64,
        field: &Field,
        role: SupporterRole,
        potential: &PotentialParameters,
        scene: &SupportScene,
        robot_to_field: Isometry2<Robot, FieldFrame>,
    ) -> Decision {
        let parameters = self.parameters;
        let target = match &self.plan {
            Some(plan) if plan.role == role && time - plan.planned_at < parameters.replan_interval => plan.target,
            _ => {
                let minimum = Self::plan(field, role, potential, scene, robot_to_field.origin());
                let target = DefenceZone::of(field).keep_out(minimum, parameters.zone_margin);
                self.plan = Some(SupportPlan { role, scene: scene.clone(), target, planned_at: time });
                target
            }
        };
        let facing = angle_difference((scene.ball - robot_to_field.origin()).angle(), robot_to_field.theta());
        let target_in_robot = robot_to_field.inverse_transform(target);
        let motion = if target_in_robot.coords().norm() <= parameters.arrived_within {
            MotionIntent::Walk(BodyVelocity::new(0.0, 0.0, parameters.turn_gain * facing))
        } else {
            let steering = Steering {
                speed: parameters.walk_speed,
                slow_within: parameters.slow_within,
                turn_gain: parameters.turn_gain,
            };
            steering.walk_to(target_in_robot, facing)
        };
        Decision { motion, look: Look::Ball }
    }
}

/// `point`, or the nearest point on the way to the centre spot that is on `field`'s carpet (the
/// centre spot for a point that is not a number).
fn onto_carpet(field: &Field, point: Point2<FieldFrame>) -> Point2<FieldFrame> {
    if !(point.x.is_finite() && point.y.is_finite()) {
        return Point2::origin();
    }
    let mut scale = 1.0;
    while scale > 0.0 && !field.contains(point.x * scale, point.y * scale) {
        scale -= 0.01;
    }
    Point2::new(point.x * scale.max(0.0), point.y * scale.max(0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_off_the_carpet_are_brought_onto_it() {
        let field = Field::default();
        let inside = Point2::new(1.0, 0.5);
        assert_eq!(onto_carpet(&field, inside), inside);
        let beyond = onto_carpet(&field, Point2::new(3.0, 2.0));
        assert!(field.contains(beyond.x, beyond.y) && beyond.x > 1.5, "{beyond:?}");
    }

    #[test]
    fn a_supporter_walks_towards_its_minimum_and_replans_on_its_interval() {
        let field = Field::default();
        let potential = PotentialParameters::default();
        let scene =
            SupportScene { ball: Point2::new(0.5, 0.3), attacker: Some(Point2::new(0.3, 0.3)), teammates: vec![] };
        let mut supporter = Supporter::new(SupporterParameters::default());
        let robot = Isometry2::new(-1.0, -0.8, 0.0);
        let role = SupporterRole::Defensive;
        let decision = supporter.decide(0.0, &field, role, &potential, &scene, robot);
        let minimum = Supporter::plan(&field, role, &potential, &scene, robot.origin());
        let zone = DefenceZone::of(&field);
        assert!(zone.distance_outside(minimum) < 0.4, "this minimum is near the own goal: {minimum:?}");
        let minimum = zone.keep_out(minimum, 0.4);
        assert_eq!(supporter.target(), Some(minimum), "moved out of the zone");
        let plan = supporter.last_plan().unwrap();
        assert_eq!((plan.role, &plan.scene, plan.planned_at), (role, &scene, 0.0), "the field it was made over");
        let MotionIntent::Walk(step) = decision.motion else { panic!("it walks") };
        let towards = robot.inverse_transform(minimum).coords();
        assert!(step.forward * towards.x + step.sideways * towards.y > 0.0, "{step:?} towards {towards:?}");
        let moved = SupportScene { ball: Point2::new(-0.5, 0.0), ..scene.clone() };
        supporter.decide(0.1, &field, role, &potential, &moved, robot);
        assert_eq!(supporter.target(), Some(minimum), "kept until the interval passes");
        supporter.decide(0.3, &field, role, &potential, &moved, robot);
        assert_ne!(supporter.target(), Some(minimum), "planned again");
    }
}
