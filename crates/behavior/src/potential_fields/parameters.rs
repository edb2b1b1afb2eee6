//! The constants of every potential-field term and of the descent, with defaults;
//! `config/behavior/potential_fields.toml` writes them out.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use serde::{Deserialize, Serialize};

use super::{
    BallCorridor, BallDistance, BlockGoal, DefensiveBias, DescentParameters, ForwardBias, SideBias, TeammateRepulsion,
    WallRepulsion,
};

/// The terms' constants (`c_n` positive constants, `k_n` positive slopes, as the report names
/// them; SI units) and the descent's.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PotentialParameters {
    /// Eq. 2: `c1`, `k1`.
    pub wall: WallRepulsion,
    /// Eq. 3: `c2`, `k2`.
    pub ball: BallDistance,
    /// Eq. 4: `c3`, `k3`.
    pub teammate: TeammateRepulsion,
    /// Eq. 5: `k4`.
    pub forward_bias: ForwardBias,
    /// Eq. 6: `k5`.
    pub defensive_bias: DefensiveBias,
    /// Eq. 7: `c6`, `k6`.
    pub ball_corridor: BallCorridor,
    /// Eq. 8: `k7`.
    pub block_goal: BlockGoal,
    /// Eq. 9: `k8`.
    pub side_bias: SideBias,
    /// How a supporter walks down its potential.
    pub descent: DescentParameters,
}

impl PotentialParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Every constant and slope positive and finite (the report's `c_n` and `k_n`), the descent valid.
    pub fn validate(&self) -> Result<(), InvalidField> {
        for (name, value) in [
            ("wall.at_wall", self.wall.at_wall),
            ("wall.slope", self.wall.slope),
            ("ball.equilibrium", self.ball.equilibrium),
            ("ball.slope", self.ball.slope),
            ("teammate.at_teammate", self.teammate.at_teammate),
            ("teammate.slope", self.teammate.slope),
            ("forward_bias.slope", self.forward_bias.slope),
            ("defensive_bias.slope", self.defensive_bias.slope),
            ("ball_corridor.equilibrium", self.ball_corridor.equilibrium),
            ("ball_corridor.slope", self.ball_corridor.slope),
            ("block_goal.slope", self.block_goal.slope),
            ("side_bias.slope", self.side_bias.slope),
        ] {
            checks::positive(name, value)?;
        }
        self.descent.validate("descent")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_config::parse_validated_toml;

    #[test]
    fn the_shipped_file_holds_the_defaults() {
        let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/behavior/potential_fields.toml");
        assert_eq!(PotentialParameters::from_toml_file(&shipped).unwrap(), PotentialParameters::default());
    }

    #[test]
    fn a_bad_value_is_named_at_its_line_and_unknown_keys_are_refused() {
        let path = Path::new("p.toml");
        let text = "[wall]\nat_wall = 1.0\nslope = -4.0\n";
        let message = parse_validated_toml(text, path, PotentialParameters::validate).unwrap_err().to_string();
        assert!(message.starts_with("p.toml:3: wall.slope"), "{message}");
        let message =
            parse_validated_toml("[wall]\nheight = 1\n", path, PotentialParameters::validate).unwrap_err().to_string();
        assert!(message.contains("height"), "{message}");
        let parsed: PotentialParameters =
            parse_validated_toml("[side_bias]\nslope = 3.0\n", path, PotentialParameters::validate).unwrap();
        assert_eq!(parsed.side_bias.slope, 3.0);
        assert_eq!(parsed.wall, WallRepulsion::default());
    }
}
