//! The CMPack team's play (the CMPack'02 report, section 4): the bids and the auctions that give
//! each field player its role (4.2), the primary attacker and the goalie (4.4), the supporters on
//! their potential fields (4.3), and [`CmpackPlayer`], which puts them together behind the
//! [`Behaviour`](crate::Behaviour) interface. Everything is in the field frame of the robot's own
//! team (+x towards the goal it attacks), SI units.

mod attacker;
mod bids;
mod goalie;
mod own_packets;
mod parameters;
mod player;
mod role_assignment;
mod supporter;

pub use attacker::{Attacker, AttackerParameters, AttackerView};
pub use bids::{BidParameters, Bidder, bid};
pub use goalie::{Goalie, GoalieParameters};
pub use parameters::{HeadPolicy, TeamPlayParameters};
pub use player::CmpackPlayer;
pub use role_assignment::{AUCTION_ORDER, Candidate, RoleAssignment, RoleParameters, auction};
pub use supporter::{SupportPlan, SupportScene, Supporter, SupporterParameters};
