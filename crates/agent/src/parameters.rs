//! The agent's own constants, with defaults; `config/agent/agent.toml` writes them out.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use serde::{Deserialize, Serialize};

use crate::HeadControl;

/// The agent's constants (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AgentParameters {
    /// A team message goes out this often, seconds (2 Hz in the CMPack'02 report).
    pub message_interval: f64,
    /// How the head is driven.
    pub head: HeadControl,
}

impl Default for AgentParameters {
    fn default() -> Self {
        Self { message_interval: 0.5, head: HeadControl::default() }
    }
}

impl AgentParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// The interval positive and the head's constants valid.
    pub fn validate(&self) -> Result<(), InvalidField> {
        checks::positive("message_interval", self.message_interval)?;
        self.head.validate("head")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_holds_the_defaults() {
        let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/agent/agent.toml");
        assert_eq!(AgentParameters::from_toml_file(&shipped).unwrap(), AgentParameters::default());
        let silent = AgentParameters { message_interval: 0.0, ..AgentParameters::default() };
        assert_eq!(silent.validate().unwrap_err().field, "message_interval");
    }
}
