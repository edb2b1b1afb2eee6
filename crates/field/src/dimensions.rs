//! The sizes of the field's parts, with the design's defaults (section 4), metres.

use serde::{Deserialize, Serialize};

use crate::FieldColor;

/// The carpet inside the walls.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Carpet {
    /// Inside length along the field x axis, wall to wall, metres.
    pub length: f64,
    /// Inside width along the field y axis, wall to wall, metres.
    pub width: f64,
    /// Leg length of the triangles cutting each corner, metres.
    pub corner_cut: f64,
}

impl Default for Carpet {
    fn default() -> Self {
        Self { length: 4.40, width: 2.90, corner_cut: 0.50 }
    }
}

/// The white wall around the carpet.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Walls {
    /// Height above the carpet, metres.
    pub height: f64,
}

impl Default for Walls {
    fn default() -> Self {
        Self { height: 0.10 }
    }
}

/// The white lines painted on the carpet.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Lines {
    /// Width of every line, metres.
    pub width: f64,
    /// Diameter of the centre circle, measured to the middle of its line, metres.
    pub centre_circle_diameter: f64,
    /// Size of each penalty area across the field (along y), metres.
    pub penalty_area_width: f64,
    /// Size of each penalty area out from the goal wall (along x), metres.
    pub penalty_area_depth: f64,
}

impl Default for Lines {
    fn default() -> Self {
        Self { width: 0.025, centre_circle_diameter: 0.30, penalty_area_width: 1.00, penalty_area_depth: 0.50 }
    }
}

/// The two goals, open boxes behind the end walls.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Goals {
    /// Width of the mouth (along y), metres.
    pub width: f64,
    /// Height of the goal walls, metres.
    pub height: f64,
    /// Depth behind the end wall (along x), metres.
    pub depth: f64,
    /// Colour of the goal at +x, the one this team attacks.
    pub attacked_colour: FieldColor,
    /// Colour of the goal at -x, the one this team defends.
    pub defended_colour: FieldColor,
}

impl Default for Goals {
    fn default() -> Self {
        Self {
            width: 0.60,
            height: 0.30,
            depth: 0.30,
            attacked_colour: FieldColor::Yellow,
            defended_colour: FieldColor::Cyan,
        }
    }
}

/// The shape every marker shares: a cylinder with a white base and two colour bands on top.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MarkerShape {
    /// Cylinder radius, metres.
    pub radius: f64,
    /// Height of each of the two colour bands, metres.
    pub band_height: f64,
    /// Height of the top of the upper band above the carpet, metres.
    pub top_height: f64,
}

impl Default for MarkerShape {
    fn default() -> Self {
        Self { radius: 0.05, band_height: 0.10, top_height: 0.40 }
    }
}

impl MarkerShape {
    /// Height where the white base ends and the lower band begins, metres.
    pub fn base_top_height(&self) -> f64 {
        self.top_height - 2.0 * self.band_height
    }
}

/// The ball.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Ball {
    /// Diameter, metres.
    pub diameter: f64,
}

impl Default for Ball {
    fn default() -> Self {
        Self { diameter: 0.085 }
    }
}

impl Ball {
    /// Radius, metres (also the height of its centre above the carpet).
    pub fn radius(&self) -> f64 {
        self.diameter / 2.0
    }
}
