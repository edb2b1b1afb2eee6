//! Reading parameter files (TOML, unknown keys rejected) with errors that name the file, the line
//! and the field at fault.

use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;
use thiserror::Error;

/// A parameter or script file that could not be used.
#[derive(Debug, Error)]
pub enum ParameterFileError {
    /// The file could not be read.
    #[error("{}: cannot read", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The file does not parse, or names a key that does not exist (the parser's message gives
    /// the line, column and key).
    #[error("{}: {message}", path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// A value parses but is not allowed.
    #[error("{}:{}: {field}: {message}", path.display(), line.map_or_else(|| "?".to_owned(), |line| line.to_string()))]
    Invalid {
        /// The file.
        path: PathBuf,
        /// The 1-based line of the field, when it is written in the file.
        line: Option<usize>,
        /// The field, as `table.key`.
        field: String,
        /// What is wrong with it.
        message: String,
    },
}

/// A value that is not allowed, found by a validation step, before the file and line are known.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidField {
    /// The field, as `table.key` or `key`.
    pub field: String,
    /// What is wrong with it.
    pub message: String,
}

impl InvalidField {
    /// An invalid `field` with a message.
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self { field: field.into(), message: message.into() }
    }
}

/// Reads and parses a TOML file as `T`; `validate` then checks values, and its complaint is
/// reported at the line where the field is written.
pub fn read_toml_file<T: DeserializeOwned>(
    path: &Path,
    validate: impl FnOnce(&T) -> Result<(), InvalidField>,
) -> Result<T, ParameterFileError> {
    let text =
        std::fs::read_to_string(path).map_err(|source| ParameterFileError::Read { path: path.to_owned(), source })?;
    parse_toml(&text, path, validate)
}

/// Parses TOML `text` (read from `path`, which the errors name) as `T` and validates it.
pub fn parse_toml<T: DeserializeOwned>(
    text: &str,
    path: &Path,
    validate: impl FnOnce(&T) -> Result<(), InvalidField>,
) -> Result<T, ParameterFileError> {
    let value: T = toml::from_str(text)
        .map_err(|error| ParameterFileError::Parse { path: path.to_owned(), message: error.to_string() })?;
    validate(&value).map_err(|invalid| ParameterFileError::Invalid {
        path: path.to_owned(),
        line: line_of_field(text, &invalid.field),
        field: invalid.field,
        message: invalid.message,
    })?;
    Ok(value)
}

/// The 1-based line where `field` (`key`, or `table.key` for a key in `[table]`) is assigned.
pub fn line_of_field(text: &str, field: &str) -> Option<usize> {
    let (table, key) = field.rsplit_once('.').unwrap_or(("", field));
    let mut current_table = String::new();
    for (index, line) in text.lines().enumerate() {
        let line = line.trim();
        if let Some(header) = line.strip_prefix('[').and_then(|rest| rest.strip_suffix(']')) {
            current_table = header.trim().to_owned();
        } else if current_table == table
            && let Some((assigned, _)) = line.split_once('=')
            && assigned.trim() == key
        {
            return Some(index + 1);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_keys_inside_their_tables() {
        let text = "period = 0.4\n\n[lf]\nlift_time = 0.0\n[rf]\nlift_time = 0.5\n";
        assert_eq!(line_of_field(text, "period"), Some(1));
        assert_eq!(line_of_field(text, "rf.lift_time"), Some(6));
        assert_eq!(line_of_field(text, "lh.lift_time"), None);
    }
}
