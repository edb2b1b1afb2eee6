//! Every tunable number of the renderer in one file: the palette, the camera effects and the drawn
//! robots' sizes, with built-in defaults; a TOML file overrides any of them and may not add others.

use std::path::Path;

use cmpack_config::{TomlFileError, read_toml_file};
use serde::{Deserialize, Serialize};

use crate::render::{CameraEffects, Palette, RobotAppearance};

/// The renderer's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RenderParameters {
    /// Surface colours.
    pub palette: Palette,
    /// What the camera does to them.
    pub effects: CameraEffects,
    /// How other robots are drawn.
    pub robot_appearance: RobotAppearance,
}

impl RenderParameters {
    /// The defaults with camera effects off (see [`CameraEffects::clean`]).
    pub fn clean() -> Self {
        Self { effects: CameraEffects::clean(), ..Self::default() }
    }

    /// Reads a TOML parameter file over the defaults.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_toml_file(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_parameter_file_holds_exactly_the_defaults() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/render/default.toml");
        assert_eq!(RenderParameters::from_toml_file(&path).unwrap(), RenderParameters::default());
    }

    #[test]
    fn unknown_keys_are_refused_with_their_line() {
        let error = toml::from_str::<RenderParameters>("[effects]\nvignetting = 0.2\nvignette = 0.1\n").unwrap_err();
        let message = error.to_string();
        assert!(message.contains("vignette") && message.contains("line 3"), "{message}");
    }
}
