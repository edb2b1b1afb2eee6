//! What can stop an evaluation run.

use cmpack_aibo::{JointLimitError, PostureError};
use cmpack_motion::IkError;
use cmpack_vision::FileError;
use thiserror::Error;

use crate::render::SceneError;

/// An evaluation run that could not go on.
#[derive(Debug, Error)]
pub enum EvalError {
    /// The shipped threshold table or colour classes did not load.
    #[error("the vision's shipped table: {0}")]
    Table(#[from] FileError),
    /// The robot was placed off the field.
    #[error("the scene: {0}")]
    Scene(#[from] SceneError),
    /// A rendered frame could not become an image.
    #[error("a rendered frame: {0}")]
    Frame(String),
    /// The walk engine's standing pose is out of reach.
    #[error("the walk engine: {0}")]
    Walk(#[from] IkError),
    /// The walk put the body in a posture the camera chain refuses.
    #[error("the body's posture: {0}")]
    Posture(#[from] PostureError),
    /// The scan asked for head angles beyond the joint limits.
    #[error("the head scan: {0}")]
    Head(#[from] JointLimitError),
    /// No place on the carpet meets the evaluation's constraints.
    #[error("no place for {what}: {why}")]
    NoPlace {
        /// What was to be placed.
        what: &'static str,
        /// Which constraint leaves no room.
        why: String,
    },
}
