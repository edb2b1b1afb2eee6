//! What can stop a corridor walk.

use cmpack_aibo::JointLimitError;
use cmpack_field::FieldError;
use cmpack_vision::FileError;
use cmpack_vision::sonar::SonarError;
use cmpack_world::{NonFiniteMotion, RadialParameterError};
use thiserror::Error;

use crate::render::SceneError;

/// A corridor walk that could not be set up or go on.
#[derive(Debug, Error)]
pub enum CorridorWalkError {
    /// The corridor's width or corner cut makes no field.
    #[error("the corridor's field")]
    Field(#[source] FieldError),
    /// The table shipped for rendered frames did not load.
    #[error("the built-in table for rendered frames")]
    Table(#[source] FileError),
    /// The visual sonar's colours are missing from the table.
    #[error(transparent)]
    Sonar(#[from] SonarError),
    /// The radial model's constants are out of range.
    #[error(transparent)]
    Radial(#[from] RadialParameterError),
    /// The commanded motion is not a finite step.
    #[error(transparent)]
    Motion(#[from] NonFiniteMotion),
    /// The head scan asked for angles beyond the joint limits.
    #[error("the scanning head")]
    Head(#[source] JointLimitError),
    /// The robot walked where no scene can be drawn (off the field, say).
    #[error("frame {frame} at {time:.2} s")]
    Scene {
        /// The frame's number, from 0.
        frame: usize,
        /// The frame's time, seconds.
        time: f64,
        /// Why the scene failed.
        #[source]
        source: SceneError,
    },
    /// A rendered frame could not become an image.
    #[error("{0}")]
    Image(String),
}
