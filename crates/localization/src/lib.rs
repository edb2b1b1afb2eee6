//! Localization for cmpack: where the robot is on the field, from the landmarks it sees (the six
//! markers and four goal edges, by name, with a range and a bearing) and the odometry of its walk.
//! It knows nothing of vision or the simulator, so it can be fed from any robot's logs.
//!
//! Two filters behind one [`Localizer`] interface: [`Pcbl`], the CMPack'02 report's
//! constraint-based Gaussian localization (section 2), and [`ParticleFilter`], Monte Carlo
//! localization with sensor resetting, the usual alternative of its time, against which PCBL is measured.

mod estimate;
mod landmark_map;
mod motion_model;
mod observation;
mod observation_model;
pub mod particles;
pub mod pcbl;
mod start;

pub use estimate::{Localizer, PoseEstimate};
pub use landmark_map::{LandmarkId, LandmarkMap, MapLandmark};
pub use motion_model::{MotionModel, MotionNoise};
pub use observation::{
    LandmarkObservation, MAX_LANDMARK_RANGE, MAX_ODOMETRY_STEP, Odometry, is_plausible_step, usable_range,
};
pub use observation_model::{DistanceDeviation, LandmarkNoise, MIN_DEVIATION_DISTANCE, ObservationModel};
pub use particles::{ParticleFilter, ParticleParameters};
pub use pcbl::{Pcbl, PcblParameters};
pub use start::Start;
