//! One robot's cycle, composed from the crates below it. So far the step from what the vision
//! reports to what localization takes: the markers and goal edges seen, as named landmarks with a
//! range and a bearing.

mod percept_landmarks;

pub use percept_landmarks::PerceptLandmarks;
