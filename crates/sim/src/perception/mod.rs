//! What a simulated robot perceives: the landmarks, the ball and the robots truly in view (robots'
//! bodies hiding what is behind them); modelled perception, which draws the vision's reports from
//! the truth with the fitted noise instead of rendering; and the fits of that noise to what the
//! vision reports on rendered frames.

mod fit;
mod fit_file;
mod in_view;
mod landmark_reports;
mod modelled;
mod object_fit;
mod object_reports;
mod objects_in_view;
mod occlusion;
mod perception_noise;
mod rendered;
mod sight;

pub use fit::{
    FIT_BIN_WIDTH, FIT_MIN_BIN_REPORTS, FIT_MIN_FIXED, FitBin, KindFit, KindSamples, ReportError, Sighting,
    fit_deviation, fit_kind, fit_observation_model,
};
pub use fit_file::{
    OBSERVATION_FIT_FRAMES, OBSERVATION_FIT_SEED, PERCEPTION_FIT_FRAMES, PERCEPTION_FIT_SEED, fitted_model_file,
    fitted_perception_file,
};
pub use in_view::{LandmarkInView, landmarks_in_view};
pub use landmark_reports::gather_landmark_reports;
pub use modelled::{IN_VIEW_MARGIN, ModelledPerception};
pub use object_fit::{DetectionBin, FIT_MIN_DETECTION_RATE, ObjectFit, fit_object, fit_perception_noise};
pub use object_reports::{ROBOT_MATCH_BEARING, gather_object_reports};
pub use objects_in_view::{ObjectInView, RobotInView, ball_in_view, robots_in_view};
pub use occlusion::{BodyShape, RobotBodies};
pub use perception_noise::{ObjectNoise, PerceptionNoise};
pub use rendered::RenderedPerception;
pub use sight::Sight;
