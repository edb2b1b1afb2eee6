//! Shared geometry for cmpack: angle normalisation, planar poses and the right-handed
//! axis rotations of the design's frame conventions (SI units, counter-clockwise positive).

mod angle;
mod pose2;
mod rotation;

pub use angle::{angle_difference, degrees, normalize_angle};
pub use pose2::Pose2;
pub use rotation::{rotation_x, rotation_y, rotation_z};

/// Re-exported so that dependants name the same nalgebra types.
pub use nalgebra;
