//! The whole field as data: built-in defaults, or a TOML file that overrides some of them.

use std::path::{Path, PathBuf};

use cmpack_config::{TomlFileError, parse_toml, read_toml_file};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::{Ball, Carpet, FieldColor, Goals, Lines, MarkerPlacement, MarkerShape, Walls, default_markers};

/// The field of the design's section 4, in the field frame (origin at the centre spot, +x towards
/// the attacked goal, +y left, z up), metres.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Field {
    /// The carpet inside the walls.
    pub carpet: Carpet,
    /// The white wall around it.
    pub walls: Walls,
    /// The painted lines.
    pub lines: Lines,
    /// The two goals.
    pub goals: Goals,
    /// The shape all markers share.
    pub marker_shape: MarkerShape,
    /// The markers; their order gives their landmark ids.
    pub markers: Vec<MarkerPlacement>,
    /// The ball.
    pub ball: Ball,
}

/// What a field file may hold: any subset of the sections, unknown keys refused.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct FieldFile {
    carpet: Carpet,
    walls: Walls,
    lines: Lines,
    goals: Goals,
    marker_shape: MarkerShape,
    markers: Option<Vec<MarkerPlacement>>,
    ball: Ball,
}

/// A field file that could not be read, did not parse, or describes an impossible field.
#[derive(Debug, Error)]
pub enum FieldError {
    /// The file could not be read or is not valid TOML for a field (the message names line, column and key).
    #[error(transparent)]
    File(#[from] TomlFileError),
    /// A value is out of its range.
    #[error("{path}: {key} = {value}: {reason}")]
    Invalid {
        /// The file (or `<built-in>`).
        path: PathBuf,
        /// The key at fault, as written in the file (`carpet.corner_cut`).
        key: String,
        /// Its value.
        value: String,
        /// What it must be.
        reason: String,
    },
}

impl Default for Field {
    fn default() -> Self {
        Field::from_file_contents(FieldFile::default())
    }
}

/// Which end of the field a goal is at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GoalEnd {
    /// The goal at +x, which this team attacks.
    Attacked,
    /// The goal at -x, which this team defends.
    Defended,
}

impl GoalEnd {
    /// Both ends, attacked first.
    pub const BOTH: [GoalEnd; 2] = [GoalEnd::Attacked, GoalEnd::Defended];

    /// +1 for the attacked goal (at +x), -1 for the defended one.
    pub fn x_sign(self) -> f64 {
        match self {
            GoalEnd::Attacked => 1.0,
            GoalEnd::Defended => -1.0,
        }
    }

    /// The name used in files (`attacked`, `defended`).
    pub fn name(self) -> &'static str {
        match self {
            GoalEnd::Attacked => "attacked",
            GoalEnd::Defended => "defended",
        }
    }
}

impl Field {
    /// Reads a TOML field file; sections and keys it does not set keep their defaults (the default
    /// markers follow the file's carpet width and goal colours), unknown keys are an error.
    pub fn from_toml_file(path: &Path) -> Result<Field, FieldError> {
        Field::checked(read_toml_file(path)?, path)
    }

    /// Parses a field from TOML text; `path` names it in errors.
    pub fn from_toml_str(text: &str, path: &Path) -> Result<Field, FieldError> {
        Field::checked(parse_toml(text, path)?, path)
    }

    fn checked(file: FieldFile, path: &Path) -> Result<Field, FieldError> {
        let field = Field::from_file_contents(file);
        field.validate(path)?;
        Ok(field)
    }

    fn from_file_contents(file: FieldFile) -> Field {
        let markers = file.markers.unwrap_or_else(|| {
            default_markers(
                file.carpet.width,
                file.marker_shape.radius,
                file.goals.attacked_colour,
                file.goals.defended_colour,
            )
        });
        Field {
            carpet: file.carpet,
            walls: file.walls,
            lines: file.lines,
            goals: file.goals,
            marker_shape: file.marker_shape,
            markers,
            ball: file.ball,
        }
    }

    /// The same physical field in the other team's field frame (turned half a turn: +x towards the
    /// goal this team defends): the goals' colours swap, each marker stands at the turned place
    /// with its own band colours, and takes the name that place has (`attacked-left` ...).
    pub fn seen_from_other_end(&self) -> Field {
        let mut turned = self.clone();
        turned.goals.attacked_colour = self.goals.defended_colour;
        turned.goals.defended_colour = self.goals.attacked_colour;
        for marker in &mut turned.markers {
            marker.x = -marker.x;
            marker.y = -marker.y;
            let end = match marker.x {
                x if x > 0.5 => "attacked",
                x if x < -0.5 => "defended",
                _ => "halfway",
            };
            marker.name = format!("{end}-{}", if marker.y > 0.0 { "left" } else { "right" });
        }
        turned
    }

    /// Half the inside length: the x of the attacked goal's wall, metres.
    pub fn half_length(&self) -> f64 {
        self.carpet.length / 2.0
    }

    /// Half the inside width: the y of the left wall, metres.
    pub fn half_width(&self) -> f64 {
        self.carpet.width / 2.0
    }

    /// The colour of the goal at `end`.
    pub fn goal_colour(&self, end: GoalEnd) -> FieldColor {
        match end {
            GoalEnd::Attacked => self.goals.attacked_colour,
            GoalEnd::Defended => self.goals.defended_colour,
        }
    }

    /// True when the field-frame point `(x, y)` is on the carpet inside the walls (edges included).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let (ax, ay) = (x.abs(), y.abs());
        ax <= self.half_length()
            && ay <= self.half_width()
            && ax + ay <= self.half_length() + self.half_width() - self.carpet.corner_cut
    }

    /// The goal whose floor (behind the end wall, inside the goal box) holds the field-frame point `(x, y)`.
    pub fn goal_containing(&self, x: f64, y: f64) -> Option<GoalEnd> {
        let inside = x.abs() > self.half_length()
            && x.abs() <= self.half_length() + self.goals.depth
            && y.abs() <= self.goals.width / 2.0;
        inside.then_some(if x > 0.0 { GoalEnd::Attacked } else { GoalEnd::Defended })
    }

    /// True when the field-frame point `(x, y)` is where the ball or a robot can be: on the carpet
    /// inside the walls or on a goal's floor.
    pub fn within_walls(&self, x: f64, y: f64) -> bool {
        self.contains(x, y) || self.goal_containing(x, y).is_some()
    }

    fn validate(&self, path: &Path) -> Result<(), FieldError> {
        let invalid = |key: &str, value: String, reason: &str| FieldError::Invalid {
            path: path.to_owned(),
            key: key.to_owned(),
            value,
            reason: reason.to_owned(),
        };
        let positive = [
            ("carpet.length", self.carpet.length),
            ("carpet.width", self.carpet.width),
            ("walls.height", self.walls.height),
            ("lines.width", self.lines.width),
            ("lines.centre_circle_diameter", self.lines.centre_circle_diameter),
            ("lines.penalty_area_width", self.lines.penalty_area_width),
            ("lines.penalty_area_depth", self.lines.penalty_area_depth),
            ("goals.width", self.goals.width),
            ("goals.height", self.goals.height),
            ("goals.depth", self.goals.depth),
            ("marker_shape.radius", self.marker_shape.radius),
            ("marker_shape.band_height", self.marker_shape.band_height),
            ("ball.diameter", self.ball.diameter),
        ];
        for (key, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(invalid(key, value.to_string(), "must be a positive number of metres"));
            }
        }
        let corner_cut = self.carpet.corner_cut;
        if !(corner_cut.is_finite() && corner_cut >= 0.0 && corner_cut < self.half_width().min(self.half_length())) {
            return Err(invalid(
                "carpet.corner_cut",
                corner_cut.to_string(),
                &format!(
                    "must be in [0, half the smaller of the carpet's width and length = {} m)",
                    self.half_width().min(self.half_length())
                ),
            ));
        }
        if self.goals.width >= self.carpet.width - 2.0 * corner_cut {
            return Err(invalid("goals.width", self.goals.width.to_string(), "must leave room for the end walls"));
        }
        if self.marker_shape.base_top_height() < 0.0 {
            return Err(invalid(
                "marker_shape.top_height",
                self.marker_shape.top_height.to_string(),
                "must be at least twice marker_shape.band_height",
            ));
        }
        for (key, class) in [
            ("goals.attacked_colour", self.goals.attacked_colour),
            ("goals.defended_colour", self.goals.defended_colour),
        ] {
            if class == FieldColor::Background {
                return Err(invalid(key, class.name().to_owned(), "a goal needs a colour"));
            }
        }
        for (index, marker) in self.markers.iter().enumerate() {
            if marker.top == FieldColor::Background || marker.bottom == FieldColor::Background {
                return Err(invalid(
                    &format!("markers[{index}] ({})", marker.name),
                    "background".to_owned(),
                    "bands need colours",
                ));
            }
            if !(marker.x.is_finite() && marker.y.is_finite()) {
                return Err(invalid(
                    &format!("markers[{index}] ({})", marker.name),
                    format!("({}, {})", marker.x, marker.y),
                    "must be finite",
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_field_has_the_design_numbers() {
        let field = Field::default();
        assert_eq!((field.carpet.length, field.carpet.width, field.carpet.corner_cut), (4.40, 2.90, 0.50));
        assert_eq!(field.walls.height, 0.10);
        assert_eq!((field.goals.width, field.goals.height, field.goals.depth), (0.60, 0.30, 0.30));
        assert_eq!(field.markers.len(), 6);
        assert_eq!(field.ball.diameter, 0.085);
        assert!((field.marker_shape.base_top_height() - 0.20).abs() < 1e-12);
        assert!(field.validate(Path::new("<built-in>")).is_ok());
    }

    #[test]
    fn the_corner_cut_is_outside_the_field() {
        let field = Field::default();
        assert!(field.contains(0.0, 0.0));
        assert!(field.contains(2.2, 0.0));
        assert!(!field.contains(2.19, 1.44));
        assert!(field.contains(1.69, 1.44));
        assert!(!field.contains(0.0, 1.46));
        assert_eq!(field.goal_containing(2.4, 0.1), Some(GoalEnd::Attacked));
        assert_eq!(field.goal_containing(-2.3, -0.29), Some(GoalEnd::Defended));
        assert_eq!(field.goal_containing(2.4, 0.4), None);
        assert_eq!(field.goal_containing(2.1, 0.0), None);
        assert!(field.within_walls(2.1, 0.0) && field.within_walls(2.4, 0.1) && !field.within_walls(2.4, 0.4));
    }

    #[test]
    fn a_partial_file_keeps_defaults_and_moves_the_default_markers_with_the_width() {
        let field = Field::from_toml_str("[carpet]\nwidth = 3.0\n", Path::new("f.toml")).unwrap();
        assert_eq!(field.carpet.length, 4.40);
        assert!((field.markers[0].y - 1.55).abs() < 1e-12);
    }

    #[test]
    fn unknown_keys_name_the_file_and_line() {
        let error = Field::from_toml_str("[carpet]\nlength = 4.4\nlenght = 4.4\n", Path::new("f.toml")).unwrap_err();
        let message = error.to_string();
        assert!(message.contains("f.toml") && message.contains("line 3") && message.contains("lenght"), "{message}");
    }

    #[test]
    fn impossible_values_name_the_key() {
        let error = Field::from_toml_str("[goals]\nwidth = -1\n", Path::new("f.toml")).unwrap_err().to_string();
        assert!(error.contains("goals.width") && error.contains("-1"), "{error}");
        let error = Field::from_toml_str("[goals]\nwidth = 2.5\n", Path::new("f.toml")).unwrap_err().to_string();
        assert!(error.contains("end walls"), "{error}");
    }

    #[test]
    fn the_other_end_sees_the_same_markers_at_turned_places_under_the_names_of_those_places() {
        let field = Field::default();
        let turned = field.seen_from_other_end();
        assert_eq!(turned.goal_colour(GoalEnd::Attacked), FieldColor::Cyan);
        for marker in &field.markers {
            let same =
                turned.markers.iter().find(|other| other.top == marker.top && other.bottom == marker.bottom).unwrap();
            assert_eq!((same.x, same.y), (-marker.x, -marker.y));
        }
        let names: Vec<&str> = turned.markers.iter().map(|marker| marker.name.as_str()).collect();
        for name in
            ["attacked-left", "attacked-right", "halfway-left", "halfway-right", "defended-left", "defended-right"]
        {
            assert!(names.contains(&name), "{names:?}");
        }
        let attacked_left = turned.markers.iter().find(|marker| marker.name == "attacked-left").unwrap();
        assert_eq!(
            (attacked_left.top, attacked_left.bottom),
            (FieldColor::Cyan, FieldColor::Pink),
            "pink below on this side"
        );
        assert_eq!(turned.seen_from_other_end(), field);
    }

    #[test]
    fn markers_can_be_replaced_from_the_file() {
        let text = "[[markers]]\nname = \"only\"\nx = 0.0\ny = 1.5\ntop = \"pink\"\nbottom = \"green\"\n";
        let field = Field::from_toml_str(text, Path::new("f.toml")).unwrap();
        assert_eq!(field.markers.len(), 1);
        assert_eq!(field.markers[0].bottom, FieldColor::Green);
    }
}
