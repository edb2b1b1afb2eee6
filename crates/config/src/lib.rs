//! Reading parameter files. Every cmpack parameter file is TOML read over built-in defaults (the
//! types carry `#[serde(default, deny_unknown_fields)]`), so an unknown key is an error; errors
//! name the file, and the parser's message names the line, column and key.

use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;
use thiserror::Error;

/// A parameter file that could not be read or did not parse.
#[derive(Debug, Error)]
pub enum TomlFileError {
    /// The file could not be read.
    #[error("{path}: cannot read")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The text is not valid for the type (the message names line, column and key).
    #[error("{path}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
}

/// Parses TOML `text` as a `T`; `path` names it in the error.
pub fn parse_toml<T: DeserializeOwned>(text: &str, path: &Path) -> Result<T, TomlFileError> {
    toml::from_str(text).map_err(|error| TomlFileError::Parse { path: path.to_owned(), message: error.to_string() })
}

/// Reads and parses the TOML file at `path` as a `T`.
pub fn read_toml_file<T: DeserializeOwned>(path: &Path) -> Result<T, TomlFileError> {
    let text = std::fs::read_to_string(path).map_err(|source| TomlFileError::Read { path: path.to_owned(), source })?;
    parse_toml(&text, path)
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
}
