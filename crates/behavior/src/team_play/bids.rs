//! The bids for the three field roles (the CMPack'02 report, section 4.2). A bid is computed from
//! what one robot knows of itself and the ball, the same way for the robot itself (from its world
//! model) and for a teammate (from that teammate's packet only), so every robot would give a
//! teammate the bid the teammate gives itself.
//!
//! - Primary attacker, Eq. 1: `theta_goal / pi + (1 - min(1, d_ball))`, with `theta_goal` the
//!   angle at the ball between the robot and the attacked goal's centre (`pi` when the robot stands
//!   right behind the ball, lined up to kick it at the goal) and `d_ball` the robot's distance to
//!   the ball in metres.
//! - Defensive supporter, the same two parts for its own task: the angle at the ball between the
//!   robot and the *attacked* goal, over `pi`, is 1 when the robot stands between the ball and its
//!   own goal (where it blocks a counter-attack, and where its potential field sends it), and the
//!   distance part is capped at [`BidParameters::supporter_range`] rather than 1 m, since a
//!   supporter's place is a metre or two from the ball.
//! - Offensive supporter: the mirror: 1 when the robot is upfield of the ball (between the ball and
//!   the attacked goal, where it waits for a missed shot), the same capped distance part.
//!
//! A robot bids [`BidParameters::incumbent_bonus`] more for the role it plays now (its packets say
//! which). This is the report's hysteresis in the bids themselves: the report notes that the bids
//! are self-reinforcing, a robot's play making it fitter for its role, but two robots near the ball
//! bid within a few tenths of each other, and the noise of their beliefs would hand the role to and
//! fro every second or two, each handover sending the new attacker to the ball from scratch.
//!
//! A robot that has not seen the ball itself within [`BidParameters::seen_within`] bids
//! [`BidParameters::unseen_ball_penalty`] less for every role: it should not take a role on a
//! teammate's word about the ball, and with the default penalty of 2.5 (each bid lies in 0 to 2.5)
//! every robot that sees the ball outbids every one that does not. The window is longer than a
//! camera's blink: a robot with the ball under its chin may not see it for a second or two.

use cmpack_config::{InvalidField, checks};
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use crate::{Role, TeamPacket};

/// The bids' constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BidParameters {
    /// The supporters' distance part is `1 - min(1, d_ball / supporter_range)`, metres.
    pub supporter_range: f64,
    /// Subtracted from every bid of a robot that does not see the ball itself ...
    pub unseen_ball_penalty: f64,
    /// ... that is, has not seen it within this time, seconds.
    pub seen_within: f64,
    /// Added to a robot's bid for the role it plays now (0: none).
    pub incumbent_bonus: f64,
}

impl Default for BidParameters {
    fn default() -> Self {
        Self { supporter_range: 2.0, unseen_ball_penalty: 2.5, seen_within: 2.0, incumbent_bonus: 0.5 }
    }
}

impl BidParameters {
    /// The range positive, the rest zero or more.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        checks::positive(&format!("{field}.supporter_range"), self.supporter_range)?;
        checks::non_negative(&format!("{field}.unseen_ball_penalty"), self.unseen_ball_penalty)?;
        checks::non_negative(&format!("{field}.seen_within"), self.seen_within)?;
        checks::non_negative(&format!("{field}.incumbent_bonus"), self.incumbent_bonus)
    }
}

/// What a bid is computed from: one robot's own view, field frame of its team.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bidder {
    /// Where the robot believes it is.
    pub position: Point2<FieldFrame>,
    /// Where it believes the ball is, if it has a belief.
    pub ball: Option<Point2<FieldFrame>>,
    /// True when it saw the ball itself within [`BidParameters::seen_within`].
    pub sees_ball: bool,
    /// The role it plays now, if any.
    pub role: Option<Role>,
}

impl Bidder {
    /// What a packet tells of its sender's bids, with `parameters`' window for seeing the ball.
    pub fn of_packet(packet: &TeamPacket, parameters: &BidParameters) -> Self {
        Self {
            position: packet.robot_to_field.origin(),
            ball: packet.ball.map(|ball| ball.position.mean),
            sees_ball: packet.ball.is_some_and(|ball| ball.seen_ago <= parameters.seen_within),
            role: Some(packet.role),
        }
    }
}

/// The angle at `ball` between `robot` and `goal`, radians in 0 to pi (`pi/2` when the robot
/// stands on the ball).
fn angle_at_ball(robot: Point2<FieldFrame>, ball: Point2<FieldFrame>, goal: Point2<FieldFrame>) -> f64 {
    let (to_robot, to_goal) = (robot - ball, goal - ball);
    if to_robot.norm() < 1e-9 || to_goal.norm() < 1e-9 {
        return std::f64::consts::FRAC_PI_2;
    }
    to_robot.angle_between(&to_goal)
}

/// The bid of `bidder` for `role` (a field role), with the attacked goal's centre at
/// `attacked_goal`; without a ball belief, the lowest bid there is.
pub fn bid(role: Role, bidder: &Bidder, attacked_goal: Point2<FieldFrame>, parameters: &BidParameters) -> f64 {
    let Some(ball) = bidder.ball else {
        return -parameters.unseen_ball_penalty;
    };
    let theta = angle_at_ball(bidder.position, ball, attacked_goal) / std::f64::consts::PI;
    let distance = bidder.position.distance(&ball);
    let value = match role {
        Role::PrimaryAttacker => theta + (1.0 - distance.min(1.0)),
        Role::DefensiveSupporter => theta + (1.0 - (distance / parameters.supporter_range).min(1.0)),
        Role::OffensiveSupporter => (1.0 - theta) + (1.0 - (distance / parameters.supporter_range).min(1.0)),
        Role::Goalie => 0.0,
    };
    let value = if bidder.role == Some(role) { value + parameters.incumbent_bonus } else { value };
    if bidder.sees_ball { value } else { value - parameters.unseen_ball_penalty }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOAL: Point2<FieldFrame> = Point2::new(2.2, 0.0);

    fn bidder(x: f64, y: f64, ball: (f64, f64), sees_ball: bool) -> Bidder {
        Bidder { position: Point2::new(x, y), ball: Some(Point2::new(ball.0, ball.1)), sees_ball, role: None }
    }

    fn attacker_bid(bidder: &Bidder) -> f64 {
        bid(Role::PrimaryAttacker, bidder, GOAL, &BidParameters::default())
    }

    #[test]
    fn the_attackers_bid_is_eq_1() {
        // Right behind the ball, half a metre off: pi/pi + (1 - 0.5).
        assert!((attacker_bid(&bidder(0.0, 0.0, (0.5, 0.0), true)) - 1.5).abs() < 1e-12);
        // Beside the ball, on the goal's side of it: the angle is a right angle.
        assert!((attacker_bid(&bidder(1.0, 0.3, (1.0, 0.0), true)) - (0.5 + 0.7)).abs() < 1e-12);
        // Between the ball and the goal, 2 m away: nothing for distance, nothing for the angle.
        assert!(attacker_bid(&bidder(1.0, 0.0, (-1.0, 0.0), true)).abs() < 1e-12);
    }

    #[test]
    fn a_robot_that_does_not_see_the_ball_is_outbid_by_any_that_does() {
        let parameters = BidParameters::default();
        for role in [Role::PrimaryAttacker, Role::DefensiveSupporter, Role::OffensiveSupporter] {
            let unseen = bid(role, &bidder(0.45, 0.0, (0.5, 0.0), false), GOAL, &parameters);
            let seen = bid(role, &bidder(-1.5, 1.2, (0.5, 0.0), true), GOAL, &parameters);
            assert!(unseen < seen, "{role:?}: {unseen} against {seen}");
            let no_ball = Bidder { ball: None, ..bidder(0.0, 0.0, (0.0, 0.0), true) };
            assert!(bid(role, &no_ball, GOAL, &parameters) <= unseen);
        }
    }

    #[test]
    fn a_robot_bids_the_incumbents_bonus_more_for_the_role_it_plays() {
        let parameters = BidParameters::default();
        let newcomer = bidder(0.0, 0.0, (0.5, 0.0), true);
        let incumbent = Bidder { role: Some(Role::PrimaryAttacker), ..newcomer };
        let of = |role, bidder: &Bidder| bid(role, bidder, GOAL, &parameters);
        let bonus = of(Role::PrimaryAttacker, &incumbent) - of(Role::PrimaryAttacker, &newcomer);
        assert!((bonus - parameters.incumbent_bonus).abs() < 1e-12 && bonus > 0.0);
        assert_eq!(
            of(Role::DefensiveSupporter, &incumbent),
            of(Role::DefensiveSupporter, &newcomer),
            "not for another role"
        );
    }

    #[test]
    fn each_supporter_bids_most_where_its_task_is() {
        let parameters = BidParameters::default();
        let ball = (0.5, 0.0);
        let (behind, ahead) = (bidder(-0.5, 0.0, ball, true), bidder(1.5, 0.0, ball, true));
        let of = |role, bidder: &Bidder| bid(role, bidder, GOAL, &parameters);
        assert!(of(Role::DefensiveSupporter, &behind) > of(Role::DefensiveSupporter, &ahead));
        assert!(of(Role::OffensiveSupporter, &ahead) > of(Role::OffensiveSupporter, &behind));
        assert!((of(Role::DefensiveSupporter, &behind) - 1.5).abs() < 1e-12);
    }
}
