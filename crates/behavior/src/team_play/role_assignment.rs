//! Role assignment (the CMPack'02 report, section 4.2): the field roles are auctioned in a fixed
//! order (primary attacker, defensive supporter, offensive supporter); each robot computes its own
//! bid and every teammate's, the highest bid wins, and winners leave the later auctions. Each robot
//! runs the auctions itself on what it knows, so the robots may disagree for a moment (late or lost
//! packets); hysteresis covers that: a role once taken is kept for [`RoleParameters::hold`] seconds.
//! Beyond the report, two rules about the primary attacker's claims (each packet says its sender's
//! role), since a doubled attacker is the costliest disagreement: a primary attacker a teammate
//! claims is not contested (the claimant gives it up itself when its own auctions say so; two
//! claimants settle it for the lower player number), and a robot that wins the primary attacker's
//! auction while no teammate claims that role takes it at once, so the role is never left empty
//! for the hold's sake (unless it gave the role up itself within the hold). The primary attacker's
//! own hysteresis is the incumbent's bonus in the bids: it gives the role up as soon as its
//! auctions say so, since a hold on a newly taken attacker's role keeps two attackers on the field
//! until the claim of the other crosses the network. A robot bids for itself on the packet its
//! teammates hold by now ([`RoleParameters::packet_settle`]), not on one still on its way.

use cmpack_config::{InvalidField, checks};
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use serde::{Deserialize, Serialize};

use super::bids::{BidParameters, Bidder, bid};
use crate::Role;

/// The field roles in the order they are auctioned.
pub const AUCTION_ORDER: [Role; 3] = [Role::PrimaryAttacker, Role::DefensiveSupporter, Role::OffensiveSupporter];

/// Role assignment's constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RoleParameters {
    /// A role once taken is kept at least this long, seconds (0: no hold); the primary attacker's
    /// hysteresis is [`BidParameters::incumbent_bonus`] instead.
    pub hold: f64,
    /// A teammate not heard from for this long is taken to be off the field and bids no more,
    /// seconds (a penalised teammate says so in its packets and is left out at once; this is for
    /// one that stopped talking).
    pub teammate_timeout: f64,
    /// A robot bids for itself on its own last packet once it is this old (until then on the one
    /// before, as its teammates still do), seconds: the network's mean latency.
    pub packet_settle: f64,
    /// The bids.
    pub bids: BidParameters,
}

impl Default for RoleParameters {
    fn default() -> Self {
        Self { hold: 1.0, teammate_timeout: 4.0, packet_settle: 0.1, bids: BidParameters::default() }
    }
}

impl RoleParameters {
    /// The hold and the settling time zero or more, the timeout positive, the bids valid.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        checks::non_negative(&format!("{field}.hold"), self.hold)?;
        checks::non_negative(&format!("{field}.packet_settle"), self.packet_settle)?;
        checks::positive(&format!("{field}.teammate_timeout"), self.teammate_timeout)?;
        self.bids.validate(&format!("{field}.bids"))
    }
}

/// A field player in the auctions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// Its player number (the lower number wins a tie).
    pub player: u8,
    /// What its bids are computed from.
    pub bidder: Bidder,
}

/// The role the auctions of `roles` (in that order; [`AUCTION_ORDER`] for all of them) give `own`
/// among `teammates` (the other field players still playing), with the attacked goal's centre at
/// `attacked_goal`. Past the roles (more field players than roles), the last role is shared.
pub fn auction(
    own: &Candidate,
    teammates: &[Candidate],
    roles: &[Role],
    attacked_goal: Point2<FieldFrame>,
    parameters: &BidParameters,
) -> Role {
    let mut remaining: Vec<&Candidate> = std::iter::once(own).chain(teammates).collect();
    for &role in roles {
        let bid_of = |candidate: &Candidate| bid(role, &candidate.bidder, attacked_goal, parameters);
        let winner = remaining
            .iter()
            .enumerate()
            .max_by(|(_, a), (_, b)| bid_of(a).total_cmp(&bid_of(b)).then(b.player.cmp(&a.player)))
            .map(|(index, _)| index);
        let Some(winner) = winner else { break };
        if remaining[winner].player == own.player {
            return role;
        }
        remaining.remove(winner);
    }
    roles.last().copied().unwrap_or(Role::OffensiveSupporter)
}

/// One robot's role over time: what the auctions gave it, held for a while once taken.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RoleAssignment {
    current: Option<(Role, f64)>,
}

impl RoleAssignment {
    /// The role to play at `now`, given that the auctions say `won`: a different role is taken
    /// only once the current one has been held for `hold` seconds.
    pub fn update(&mut self, now: f64, won: Role, hold: f64) -> Role {
        match self.current {
            Some((role, since)) if role != won && now - since < hold => role,
            Some((role, _)) if role == won => role,
            _ => {
                self.current = Some((won, now));
                won
            }
        }
    }

    /// Takes `role` at `now` whatever the hold (a conflict settled).
    pub fn take(&mut self, now: f64, role: Role) {
        if self.current() != Some(role) {
            self.current = Some((role, now));
        }
    }

    /// The role last played, if any.
    pub fn current(&self) -> Option<Role> {
        self.current.map(|(role, _)| role)
    }

    /// Forgets the role (the robot left the field): the next auction's result is taken at once.
    pub fn forget(&mut self) {
        self.current = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOAL: Point2<FieldFrame> = Point2::new(2.2, 0.0);

    fn candidate(player: u8, x: f64, y: f64, ball: (f64, f64)) -> Candidate {
        Candidate {
            player,
            bidder: Bidder {
                position: Point2::new(x, y),
                ball: Some(Point2::new(ball.0, ball.1)),
                sees_ball: true,
                role: None,
            },
        }
    }

    /// The role each of `candidates` gives itself, by the same auctions.
    fn roles(candidates: &[Candidate]) -> Vec<Role> {
        candidates
            .iter()
            .map(|own| {
                let others: Vec<Candidate> =
                    candidates.iter().filter(|other| other.player != own.player).copied().collect();
                auction(own, &others, &AUCTION_ORDER, GOAL, &BidParameters::default())
            })
            .collect()
    }

    #[test]
    fn the_roles_go_in_order_and_each_to_one_robot() {
        let ball = (0.5, 0.0);
        // Player 2 is right behind the ball; player 3 is downfield; player 4 is upfield.
        let team = [candidate(2, 0.2, 0.0, ball), candidate(3, -1.0, 0.3, ball), candidate(4, 1.5, -0.5, ball)];
        assert_eq!(roles(&team), [Role::PrimaryAttacker, Role::DefensiveSupporter, Role::OffensiveSupporter]);
        // Without the attacker the roles are filled in order by the others.
        assert_eq!(roles(&team[1..]), [Role::PrimaryAttacker, Role::DefensiveSupporter]);
        assert_eq!(roles(&team[2..]), [Role::PrimaryAttacker]);
    }

    #[test]
    fn later_auctions_alone_leave_the_first_role_out() {
        let ball = (0.5, 0.0);
        let own = candidate(2, 1.5, -0.5, ball);
        let others = [candidate(3, -1.0, 0.3, ball)];
        let parameters = BidParameters::default();
        assert_eq!(auction(&own, &others, &AUCTION_ORDER[1..], GOAL, &parameters), Role::OffensiveSupporter);
        assert_eq!(auction(&own, &[], &AUCTION_ORDER[1..], GOAL, &parameters), Role::DefensiveSupporter);
    }

    #[test]
    fn a_tie_goes_to_the_lower_player_number() {
        let ball = (0.0, 0.0);
        let team = [candidate(3, -0.5, 0.0, ball), candidate(2, -0.5, 0.0, ball)];
        assert_eq!(roles(&team), [Role::DefensiveSupporter, Role::PrimaryAttacker]);
    }

    #[test]
    fn a_role_is_held_for_the_hold_time_then_given_up() {
        let mut assignment = RoleAssignment::default();
        assert_eq!(assignment.update(0.0, Role::DefensiveSupporter, 2.0), Role::DefensiveSupporter);
        assert_eq!(assignment.update(1.0, Role::PrimaryAttacker, 2.0), Role::DefensiveSupporter);
        assert_eq!(assignment.update(2.0, Role::PrimaryAttacker, 2.0), Role::PrimaryAttacker);
        assert_eq!(assignment.update(2.5, Role::OffensiveSupporter, 0.0), Role::OffensiveSupporter, "no hysteresis");
        assignment.take(2.7, Role::DefensiveSupporter);
        assert_eq!(assignment.update(2.8, Role::PrimaryAttacker, 2.0), Role::DefensiveSupporter, "held from 2.7 s");
        assignment.forget();
        assert_eq!(assignment.current(), None);
        assert_eq!(assignment.update(2.6, Role::PrimaryAttacker, 2.0), Role::PrimaryAttacker);
    }
}
