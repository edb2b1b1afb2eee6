//! Errors from reading the files the vision uses: each names the file and where in it the problem is.

use std::path::PathBuf;

use thiserror::Error;

/// A vision input file that could not be read or is not what it should be.
#[derive(Debug, Error)]
pub enum FileError {
    /// The file could not be opened or read.
    #[error("{path}: cannot read")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A text line is malformed.
    #[error("{path}: line {line}: {message}")]
    Line {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What was found and what was expected.
        message: String,
    },
    /// Binary content is malformed or too short.
    #[error("{path}: byte {offset}: {message}")]
    Byte {
        /// The file.
        path: PathBuf,
        /// 0-based byte offset of the problem.
        offset: usize,
        /// What was found and what was expected.
        message: String,
    },
    /// The file as a whole does not fit (for example an image of the wrong size).
    #[error("{path}: {message}")]
    Content {
        /// The file.
        path: PathBuf,
        /// What was found and what was expected.
        message: String,
    },
}
