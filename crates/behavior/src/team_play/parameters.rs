//! The CMPack team's constants, with defaults; `config/behavior/team_play.toml` writes them out
//! (the supporters' potential fields have their own file, `config/behavior/potential_fields.toml`).

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use serde::{Deserialize, Serialize};

use super::{AttackerParameters, GoalieParameters, RoleParameters, SupporterParameters};

/// When the head looks for landmarks rather than at the ball.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HeadPolicy {
    /// The pose is uncertain when the position's deviation (the root of the covariance's trace)
    /// passes this, metres, ...
    pub uncertain_position: f64,
    /// ... or the heading's deviation passes this, radians.
    pub uncertain_heading: f64,
}

impl Default for HeadPolicy {
    fn default() -> Self {
        Self { uncertain_position: 0.35, uncertain_heading: 0.5 }
    }
}

impl HeadPolicy {
    /// Every value positive.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        checks::positive(&format!("{field}.uncertain_position"), self.uncertain_position)?;
        checks::positive(&format!("{field}.uncertain_heading"), self.uncertain_heading)
    }
}

/// Everything the CMPack team's play is tuned by.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TeamPlayParameters {
    /// A field player that believes it is this close to its own defence zone (or in it) walks
    /// straight out of it, whatever its role says, metres.
    pub zone_guard: f64,
    /// Role assignment and the bids.
    pub roles: RoleParameters,
    /// The primary attacker.
    pub attacker: AttackerParameters,
    /// The supporters' walking (their fields are in the potential fields' file).
    pub supporter: SupporterParameters,
    /// The goalie.
    pub goalie: GoalieParameters,
    /// Where the head looks.
    pub head: HeadPolicy,
}

impl Default for TeamPlayParameters {
    fn default() -> Self {
        Self {
            zone_guard: 0.4,
            roles: RoleParameters::default(),
            attacker: AttackerParameters::default(),
            supporter: SupporterParameters::default(),
            goalie: GoalieParameters::default(),
            head: HeadPolicy::default(),
        }
    }
}

impl TeamPlayParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Every part valid.
    pub fn validate(&self) -> Result<(), InvalidField> {
        checks::non_negative("zone_guard", self.zone_guard)?;
        self.roles.validate("roles")?;
        self.attacker.validate("attacker")?;
        self.supporter.validate("supporter")?;
        self.goalie.validate("goalie")?;
        self.head.validate("head")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_holds_the_defaults_and_bad_values_are_named() {
        let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/behavior/team_play.toml");
        assert_eq!(TeamPlayParameters::from_toml_file(&shipped).unwrap(), TeamPlayParameters::default());
        let mut bad = TeamPlayParameters::default();
        bad.attacker.reach = [0.2, 0.1];
        assert_eq!(bad.validate().unwrap_err().field, "attacker.reach");
        let mut bad = TeamPlayParameters::default();
        bad.roles.hold = -1.0;
        assert_eq!(bad.validate().unwrap_err().field, "roles.hold");
    }
}
