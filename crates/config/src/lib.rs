//! Reading parameter files. Every cmpack parameter file is TOML read over built-in defaults (the
//! types carry `#[serde(default, deny_unknown_fields)]`), so an unknown key is an error; errors
//! name the file, and the parser's message names the line, column and key. A type may also check
//! its values, and a complaint is reported at the line where the field is written.

pub mod checks;

use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;
use thiserror::Error;

/// A parameter file that could not be read, did not parse, or holds a value that is not allowed.
#[derive(Debug, Error)]
pub enum TomlFileError {
    /// The file could not be read.
    #[error("{}: cannot read", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The text is not valid for the type (the message names line, column and key).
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

/// Parses TOML `text` as a `T`; `path` names it in the error.
pub fn parse_toml<T: DeserializeOwned>(text: &str, path: &Path) -> Result<T, TomlFileError> {
    parse_validated_toml(text, path, |_| Ok(()))
}

/// Reads and parses the TOML file at `path` as a `T`.
pub fn read_toml_file<T: DeserializeOwned>(path: &Path) -> Result<T, TomlFileError> {
    read_validated_toml_file(path, |_| Ok(()))
}

/// Parses TOML `text` (read from `path`, which the errors name) as `T`; `validate` then checks the
/// values, and its complaint is reported at the line where the field is written.
pub fn parse_validated_toml<T: DeserializeOwned>(
    text: &str,
    path: &Path,
    validate: impl FnOnce(&T) -> Result<(), InvalidField>,
) -> Result<T, TomlFileError> {
    let value: T = toml::from_str(text)
        .map_err(|error| TomlFileError::Parse { path: path.to_owned(), message: error.to_string() })?;
    validate(&value).map_err(|invalid| TomlFileError::Invalid {
        path: path.to_owned(),
        line: line_of_field(text, &invalid.field),
        field: invalid.field,
        message: invalid.message,
    })?;
    Ok(value)
}

/// Reads and parses the TOML file at `path` as `T` and validates it as [`parse_validated_toml`] does.
pub fn read_validated_toml_file<T: DeserializeOwned>(
    path: &Path,
    validate: impl FnOnce(&T) -> Result<(), InvalidField>,
) -> Result<T, TomlFileError> {
    let text = std::fs::read_to_string(path).map_err(|source| TomlFileError::Read { path: path.to_owned(), source })?;
    parse_validated_toml(&text, path, validate)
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
    use serde::Deserialize;

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Sample {
        length: f64,
    }

    #[test]
    fn errors_name_the_file_and_the_line() {
        assert_eq!(parse_toml::<Sample>("length = 2.0\n", Path::new("s.toml")).unwrap(), Sample { length: 2.0 });
        let message = parse_toml::<Sample>("length = 2.0\nwidth = 1\n", Path::new("s.toml")).unwrap_err().to_string();
        assert!(message.starts_with("s.toml:") && message.contains("line 2") && message.contains("width"), "{message}");
        let message = read_toml_file::<Sample>(Path::new("/nonexistent/s.toml")).unwrap_err().to_string();
        assert!(message.contains("/nonexistent/s.toml: cannot read"), "{message}");
    }

    #[test]
    fn finds_keys_inside_their_tables() {
        let text = "period = 0.4\n\n[lf]\nlift_time = 0.0\n[rf]\nlift_time = 0.5\n";
        assert_eq!(line_of_field(text, "period"), Some(1));
        assert_eq!(line_of_field(text, "rf.lift_time"), Some(6));
        assert_eq!(line_of_field(text, "lh.lift_time"), None);
    }
}
