//! The localization evaluation (`cmpack eval localization`): one robot walks a random path on the
//! field with its head scanning, its body slipping, carried off every so often; the filters localize
//! from its odometry and what it perceives (rendered frames through the whole vision, or modelled
//! percepts), and are scored against the truth.

mod error_track;
mod parameters;
mod perception_mode;
mod pooled_scores;
mod run;
mod waypoint_walk;

pub use error_track::{ErrorTrack, FilterScores, FrameError, mean, percentile, to_milliseconds};
pub use parameters::LocalizationEvalParameters;
pub use perception_mode::{Perceiver, PerceptionKind};
pub use pooled_scores::pooled_scores;
pub use run::{EstimateSample, FilterRun, MOTION_FRAMES_PER_CAMERA_FRAME, RunRecord, RunSetup, run_localization_eval};
pub use waypoint_walk::{PLACE_TRIES, WaypointWalk, random_place};
