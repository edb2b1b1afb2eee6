//! What a simulated robot perceives: the landmarks truly in view; modelled perception, which draws
//! the vision's reports from the truth with the fitted noise instead of rendering; and the fit of
//! that noise to what the vision reports on rendered frames.

mod fit;
mod fit_file;
mod in_view;
mod modelled;

pub use fit::{
    FIT_BIN_WIDTH, FIT_MIN_BIN_REPORTS, FIT_MIN_FIXED, FitBin, KindFit, KindSamples, ReportError, fit_deviation,
    fit_kind, fit_observation_model, gather_landmark_reports,
};
pub use fit_file::{OBSERVATION_FIT_FRAMES, OBSERVATION_FIT_SEED, fitted_model_file};
pub use in_view::{LandmarkInView, landmarks_in_view};
pub use modelled::{IN_VIEW_MARGIN, ModelledPerception};
