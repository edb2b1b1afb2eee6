//! Shared geometry for cmpack: angle normalisation, the coordinate frames of the design as types
//! (points, vectors and transforms that carry their frame; a planar pose is a transform), the
//! right-handed axis rotations of the design's conventions, and the Gaussians localization and the
//! world model keep. SI units, counter-clockwise positive.

mod angle;
mod angle_gaussian;
mod framed;
pub mod frames;
mod gaussian2;
mod isometry2;
mod isometry3;
mod rotation;
mod sin_cos;

pub use angle::{angle_difference, degrees, normalize_angle};
pub use angle_gaussian::AngleGaussian;
pub use framed::{Framed, Point2, Point3, Vector2, Vector3};
pub use gaussian2::{EllipseAxes, Gaussian2};
pub use isometry2::Isometry2;
pub use isometry3::Isometry3;
pub use rotation::{rotation_x, rotation_y, rotation_z};
pub use sin_cos::sin_cos;

/// Re-exported so that dependants name the same nalgebra types.
pub use nalgebra;
