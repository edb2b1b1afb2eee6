//! The high-level vision's evaluation (`cmpack eval vision`): random, plausible game views are
//! rendered with sensor noise, the whole vision runs on each through the true head pose, and what
//! it reports is scored against the truth.
//!
//! What counts, per kind: the ball must be found when at least 30 of its pixels are visible (errors
//! within 1.5 m), and a ball reported in a frame where none is visible is false; a marker must be
//! found when both its bands are fully in view (off the image border, not occluded), its identity is
//! checked on those, and a reported marker with no visible marker near its bearing is false; a goal
//! edge must be found when both its corners are in the image and not hidden, and an edge reported
//! far from its post's bearing is false; a goal centre must be found when 200 of the goal's pixels
//! are visible; a robot when 30 of its uniform pixels are, and a robot reported outside the bearings
//! its team's visible uniforms span (give or take 5 degrees) is false.

mod run;
mod scores;
mod tally;

pub use run::{VisionReport, run_vision_eval};
pub use scores::VisionScores;
pub use tally::{Tally, TallySummary};
