//! What can stop a simulation: a match, an evaluation run, a fit.

use cmpack_aibo::{JointLimitError, PostureError};
use cmpack_motion::IkError;
use cmpack_vision::FileError;
use cmpack_vision::sonar::SonarError;
use cmpack_world::RadialParameterError;
use thiserror::Error;

use crate::render::SceneError;

/// A simulation that could not be set up or go on (the cause, where there is one, is its source:
/// `{:#}` shows both).
#[derive(Debug, Error)]
pub enum SimError {
    /// The vision's shipped table or colour classes did not load.
    #[error("the vision's shipped table")]
    Table(#[from] FileError),
    /// The visual sonar's colours are missing from the table.
    #[error("the visual sonar")]
    Sonar(#[from] SonarError),
    /// The radial model's constants are out of range.
    #[error("the radial model")]
    Radial(#[from] RadialParameterError),
    /// A robot or the ball was placed where it cannot be.
    #[error("the scene")]
    Scene(#[from] SceneError),
    /// A rendered frame could not become an image.
    #[error("a rendered frame: {0}")]
    Frame(String),
    /// The walk engine's standing pose is out of reach.
    #[error("the walk engine")]
    Walk(#[from] IkError),
    /// A body stood in a posture the camera chain refuses.
    #[error("a body's posture")]
    Posture(#[from] PostureError),
    /// A head scan asked for angles beyond the joint limits.
    #[error("the head scan")]
    Head(#[from] JointLimitError),
    /// No place on the carpet meets the constraints.
    #[error("no place for {what}: {why}")]
    NoPlace {
        /// What was to be placed.
        what: &'static str,
        /// Which constraint leaves no room.
        why: String,
    },
    /// The same robot twice, or a player number out of 1 to 4.
    #[error("the players: {0}")]
    Players(String),
    /// A thread to step robots on could not be started.
    #[error("a thread for the robots")]
    Threads(#[source] std::io::Error),
    /// The camera to record is not a playing robot's, or there are no camera frames to record.
    #[error("the recorded camera: {0}")]
    RecordCamera(String),
}

#[cfg(test)]
mod tests {
    use std::error::Error;

    use super::*;

    #[test]
    fn a_cause_is_the_source_and_not_repeated_in_the_message() {
        let cause = PostureError::Height(-1.0);
        let error = SimError::from(cause.clone());
        assert_eq!(error.to_string(), "a body's posture");
        assert_eq!(error.source().map(ToString::to_string), Some(cause.to_string()));
    }
}
