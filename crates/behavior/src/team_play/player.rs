//! One robot of the CMPack team: the goalie keeps its role; a field player takes the role the
//! auctions give it (held for a while once taken) and plays it: the primary attacker goes for the
//! ball, the supporters walk down their potential fields. The head looks for landmarks while the
//! pose is uncertain (PCBL's covariance decides), and otherwise at the ball.

use cmpack_field::GoalEnd;
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use cmpack_localization::PoseEstimate;
use cmpack_motion::{BodyVelocity, MotionStateKind};
use cmpack_world::BallSource;

use super::own_packets::OwnPackets;
use super::{
    AUCTION_ORDER, Attacker, AttackerView, Bidder, Candidate, Goalie, RoleAssignment, SupportPlan, SupportScene,
    Supporter, TeamPlayParameters, auction,
};
use crate::potential_fields::{DefenceZone, PotentialParameters, SupporterRole};
use crate::{Behaviour, Decision, GameState, Look, MotionIntent, Role, Situation};

/// The CMPack team's play for one robot.
#[derive(Debug, Clone)]
pub struct CmpackPlayer {
    parameters: TeamPlayParameters,
    potential: PotentialParameters,
    assignment: RoleAssignment,
    attacker: Attacker,
    supporter: Supporter,
    goalie: Goalie,
    role: Role,
    label: &'static str,
    /// True when the last decision was the supporter's, down its plan.
    supporting: bool,
    /// Its own last packets, to bid for itself on the one its teammates hold.
    own_packets: OwnPackets,
    /// When it last gave up the primary attacker's role, seconds.
    left_attacker_at: Option<f64>,
}

impl CmpackPlayer {
    /// A player with these constants and these potential fields.
    pub fn new(parameters: TeamPlayParameters, potential: PotentialParameters) -> Self {
        Self {
            attacker: Attacker::new(parameters.attacker),
            supporter: Supporter::new(parameters.supporter),
            goalie: Goalie::new(parameters.goalie),
            parameters,
            potential,
            assignment: RoleAssignment::default(),
            role: Role::DefensiveSupporter,
            label: "waiting",
            supporting: false,
            own_packets: OwnPackets::default(),
            left_attacker_at: None,
        }
    }

    /// The ball as this robot knows it: `(where, known now)`; a ball lost and not shared by a
    /// teammate is only a last place.
    fn ball(situation: &Situation) -> Option<(Point2<FieldFrame>, bool)> {
        let world = situation.world;
        let belief = world.ball.belief()?;
        let known = !world.ball.is_lost(situation.time, world.parameters())
            || matches!(belief.source, BallSource::Shared { .. });
        Some((belief.position.mean, known))
    }

    /// The role the auctions give this field player now, and whether it is taken at once, whatever
    /// the hold. A primary attacker a teammate claims is not contested: the robot takes the role
    /// the later auctions give it among the others; a robot that plays the primary attacker itself
    /// hands it over at once to a claimant with a lower number (a conflict settled) and keeps it
    /// against a higher one. A robot that wins the primary attacker's auction while no teammate
    /// claims that role takes it at once, unless it gave that role up itself within the hold (its
    /// teammates may be taking it over on its word); the primary attacker gives its role up at once
    /// when its own auctions give it to another (the incumbent's bonus in the bids is its hold).
    fn auctioned_role(&self, situation: &Situation) -> (Role, bool) {
        let roles = &self.parameters.roles;
        // Its own bid from what it told its teammates, as they compute it, so that all of them bid
        // on the same information; before its first packet, from its world model.
        let own = Candidate {
            player: situation.identity.player,
            bidder: self.own_packets.as_heard(situation.time, roles.packet_settle).map_or_else(
                || Bidder {
                    position: situation.robot.position.mean,
                    ball: Self::ball(situation).map(|(ball, _)| ball),
                    sees_ball: situation
                        .world
                        .ball
                        .last_seen()
                        .is_some_and(|seen| situation.time - seen <= roles.bids.seen_within),
                    role: None,
                },
                |packet| Bidder::of_packet(packet, &roles.bids),
            ),
        };
        let teammates: Vec<Candidate> = situation
            .teammates
            .current(situation.time, roles.teammate_timeout)
            .filter(|heard| !heard.packet.goalie && !heard.packet.penalised)
            .map(|heard| Candidate {
                player: heard.packet.player,
                bidder: Bidder::of_packet(&heard.packet, &roles.bids),
            })
            .collect();
        let goal = Point2::new(GoalEnd::Attacked.x_sign() * situation.field.half_length(), 0.0);
        // The teammate that claims the primary attacker, if one does (the lowest number if several);
        // a robot playing it itself only yields to a lower number.
        let claimant = situation
            .teammates
            .current(situation.time, roles.teammate_timeout)
            .filter(|heard| heard.packet.role == Role::PrimaryAttacker && !heard.packet.penalised)
            .map(|heard| heard.packet.player)
            .min()
            .filter(|&claimant| self.role != Role::PrimaryAttacker || claimant < own.player);
        match claimant {
            Some(claimant) => {
                let others: Vec<Candidate> =
                    teammates.into_iter().filter(|candidate| candidate.player != claimant).collect();
                let role = auction(&own, &others, &AUCTION_ORDER[1..], goal, &roles.bids);
                (role, self.role == Role::PrimaryAttacker)
            }
            None => {
                let won = auction(&own, &teammates, &AUCTION_ORDER, goal, &roles.bids);
                // The primary attacker's role is never left empty for the hold's sake: a robot that
                // wins it while no teammate claims it takes it at once.
                let unclaimed = !situation
                    .teammates
                    .current(situation.time, roles.teammate_timeout)
                    .any(|heard| heard.packet.role == Role::PrimaryAttacker && !heard.packet.penalised);
                let left_lately = self.left_attacker_at.is_some_and(|left| situation.time - left < roles.hold);
                // The attacker's hold is its incumbent's bonus: it gives the role up at once when
                // its auction says so, for a hold would keep two attackers on the field while a
                // newly taken role's claim crosses the network.
                let yields = self.role == Role::PrimaryAttacker && won != Role::PrimaryAttacker;
                (won, yields || (won == Role::PrimaryAttacker && unclaimed && !left_lately))
            }
        }
    }

    /// What the supporter's field is made of: the ball, the attacker (the teammate that says it
    /// plays it) and the other teammates.
    fn support_scene(&self, situation: &Situation, ball: Point2<FieldFrame>) -> SupportScene {
        let mut scene = SupportScene { ball, attacker: None, teammates: Vec::new() };
        let current = situation.teammates.current(situation.time, self.parameters.roles.teammate_timeout);
        for heard in current.filter(|heard| !heard.packet.penalised) {
            let position = heard.packet.robot_to_field.origin();
            match heard.packet.role {
                Role::PrimaryAttacker if scene.attacker.is_none() => scene.attacker = Some(position),
                _ => scene.teammates.push(position),
            }
        }
        scene
    }

    /// `look`, or the landmark scan while the pose is uncertain (never while holding the ball).
    fn head(&self, look: Look, robot: &PoseEstimate) -> Look {
        let policy = &self.parameters.head;
        let uncertain = robot.position.covariance.trace().sqrt() > policy.uncertain_position
            || robot.heading_variance.sqrt() > policy.uncertain_heading;
        if uncertain && look != Look::Hold { Look::Scan } else { look }
    }

    /// `decision`, unless the robot believes it is at the own defence zone, where a field player
    /// may not be: then it walks straight out, keeping its heading (and letting a held ball go).
    fn keep_out_of_zone(&self, situation: &Situation, decision: Decision) -> Decision {
        let zone = DefenceZone::of(situation.field);
        let position = situation.robot.position.mean;
        let guard = self.parameters.zone_guard;
        if zone.distance_outside(position) >= guard || situation.motion_state == MotionStateKind::Playing {
            return decision;
        }
        let robot_to_field = situation.robot.robot_to_field();
        let out = robot_to_field.inverse_transform(zone.keep_out(position, 2.0 * guard)).coords();
        let velocity =
            out.try_normalize(1e-9).map_or(out, |direction| direction * self.parameters.supporter.walk_speed);
        // A ball held under the chin is let go (the head comes up): the zone comes first.
        let look = if decision.look == Look::Hold { Look::Ball } else { decision.look };
        Decision { motion: MotionIntent::Walk(BodyVelocity::new(velocity.x, velocity.y, 0.0)), look }
    }

    /// The primary attacker's play (or a supporter's recovery) with the ball as this robot knows it.
    fn attack(&mut self, situation: &Situation, ball: Option<(Point2<FieldFrame>, bool)>) -> Decision {
        let view = AttackerView {
            time: situation.time,
            robot_to_field: situation.robot.robot_to_field(),
            ball: ball.filter(|(_, known)| *known).map(|(ball, _)| ball),
            last_known: ball.map(|(ball, _)| ball),
            motion_state: situation.motion_state,
            goalies_ball: ball.is_some_and(|(ball, _)| self.goalie.clears(situation.field, ball)),
            field: situation.field,
        };
        self.attacker.decide(&view)
    }

    /// A field player's play in `role`. A supporter with the ball this close recovers it as the
    /// attacker would (the report's reason for placing supporters), without taking the role.
    fn play(&mut self, situation: &Situation, role: Role) -> Decision {
        let robot_to_field = situation.robot.robot_to_field();
        let ball = Self::ball(situation);
        let recovering = self.attacker.busy()
            || ball.is_some_and(|(ball, known)| {
                known && ball.distance(&robot_to_field.origin()) <= self.parameters.supporter.recover_within
            });
        match (role, ball) {
            (Role::PrimaryAttacker, _) | (_, None) => self.attack(situation, ball),
            _ if recovering => self.attack(situation, ball),
            (_, Some((ball, _))) => {
                let supporter_role =
                    if role == Role::OffensiveSupporter { SupporterRole::Offensive } else { SupporterRole::Defensive };
                let scene = self.support_scene(situation, ball);
                self.supporting = true;
                self.supporter.decide(
                    situation.time,
                    situation.field,
                    supporter_role,
                    &self.potential,
                    &scene,
                    robot_to_field,
                )
            }
        }
    }
}

impl Behaviour for CmpackPlayer {
    fn decide(&mut self, situation: &Situation) -> Decision {
        self.supporting = false;
        self.own_packets.note(situation.own_packet);
        if situation.penalised || situation.game_state != GameState::Playing {
            self.label = if situation.penalised { "penalised" } else { "waiting" };
            if situation.penalised {
                self.assignment.forget();
            }
            self.attacker.reset();
            self.supporter.reset();
            let ball_known = Self::ball(situation).is_some();
            let look = match situation.game_state {
                GameState::Set if ball_known => Look::Ball,
                GameState::Set => Look::SearchBall,
                _ => Look::Scan,
            };
            return Decision { motion: MotionIntent::Stand, look };
        }
        if situation.identity.goalie {
            self.role = Role::Goalie;
            self.label = Role::Goalie.name();
            let ball = Self::ball(situation).filter(|(_, known)| *known).map(|(ball, _)| ball);
            let decision =
                self.goalie.decide(situation.field, situation.robot.robot_to_field(), ball, situation.motion_state);
            let look = if self.goalie.clearing() { decision.look } else { self.head(decision.look, situation.robot) };
            return Decision { look, ..decision };
        }
        let (won, settled) = self.auctioned_role(situation);
        let role = if self.role == Role::PrimaryAttacker && self.attacker.busy() && !settled {
            // With the ball in its play (trapped, held, being kicked) the attacker keeps its role.
            self.assignment.take(situation.time, Role::PrimaryAttacker);
            Role::PrimaryAttacker
        } else if settled {
            self.assignment.take(situation.time, won);
            won
        } else {
            self.assignment.update(situation.time, won, self.parameters.roles.hold)
        };
        if role != self.role {
            if self.role == Role::PrimaryAttacker {
                self.left_attacker_at = Some(situation.time);
            }
            self.attacker.reset();
            self.supporter.reset();
            self.role = role;
        }
        self.label = role.name();
        let decision = self.play(situation, role);
        let decision = self.keep_out_of_zone(situation, decision);
        Decision { look: self.head(decision.look, situation.robot), ..decision }
    }

    fn role(&self) -> &'static str {
        self.label
    }

    fn team_role(&self) -> Role {
        self.role
    }

    fn support_plan(&self) -> Option<&SupportPlan> {
        self.supporter.last_plan().filter(|_| self.supporting)
    }
}
