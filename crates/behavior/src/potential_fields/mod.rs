//! Positioning by potential fields (CMPack'02 report section 4.3, Eqs. 2-9). A supporter overlays a
//! potential over the field, the sum of a few linear terms each bounded at zero, and walks down it
//! by sampling points around itself until no sampled point is lower: a local minimum.
//!
//! One file per term, each a pure function of a field-frame point and the [`PotentialScene`] with
//! its constants; [`SupporterRole`] sums the terms each supporter uses; [`descend`] follows the
//! potential down. Everything is in the field frame of the supporter's own team (+x towards the
//! goal it attacks), metres.

mod ball_corridor;
mod ball_distance;
mod block_goal;
mod defensive_bias;
mod descent;
#[cfg(test)]
mod descent_on_scenes;
mod field_regions;
mod forward_bias;
mod grid;
mod parameters;
mod profiles;
mod roles;
mod scene;
mod segment;
mod side_bias;
mod teammate;
mod wall;

pub use ball_corridor::BallCorridor;
pub use ball_distance::BallDistance;
pub use block_goal::BlockGoal;
pub use defensive_bias::DefensiveBias;
pub use descent::{Descent, DescentEnd, DescentParameters, descend};
pub use field_regions::{CarpetOutline, DefenceZone};
pub use forward_bias::ForwardBias;
pub use grid::PotentialGrid;
pub use parameters::PotentialParameters;
pub use roles::{SupporterPotential, SupporterRole};
pub use scene::{PotentialScene, SceneError, SceneObject};
pub use side_bias::SideBias;
pub use teammate::TeammateRepulsion;
pub use wall::WallRepulsion;
