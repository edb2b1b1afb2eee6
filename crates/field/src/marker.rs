//! Where the six two-band markers stand and which colours they carry.

use serde::{Deserialize, Serialize};

use crate::FieldColor;

/// One marker: its position in the field frame and its band colours.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MarkerPlacement {
    /// A stable name, used in truth files and logs.
    pub name: String,
    /// Axis position in the field frame, x, metres.
    pub x: f64,
    /// Axis position in the field frame, y, metres.
    pub y: f64,
    /// Colour of the upper band.
    pub top: FieldColor,
    /// Colour of the lower band.
    pub bottom: FieldColor,
}

/// How far from the halfway line the four goal-end markers stand, metres (default field).
pub const DEFAULT_GOAL_END_MARKER_X: f64 = 1.35;

/// The default six markers, for a carpet of `width` and markers of `radius`: each stands just outside
/// a side wall, touching it. Pink is on top on the left (+y) side and at the bottom on the right,
/// so the band order tells the sides apart; the other colour is that of the nearer goal, or green
/// at the halfway line.
pub fn default_markers(width: f64, radius: f64, attacked: FieldColor, defended: FieldColor) -> Vec<MarkerPlacement> {
    let y = width / 2.0 + radius;
    let ends = [
        ("attacked", DEFAULT_GOAL_END_MARKER_X, attacked),
        ("halfway", 0.0, FieldColor::Green),
        ("defended", -DEFAULT_GOAL_END_MARKER_X, defended),
    ];
    let mut markers = Vec::with_capacity(6);
    for (end, x, colour) in ends {
        markers.push(MarkerPlacement { name: format!("{end}-left"), x, y, top: FieldColor::Pink, bottom: colour });
        markers.push(MarkerPlacement { name: format!("{end}-right"), x, y: -y, top: colour, bottom: FieldColor::Pink });
    }
    markers
}
