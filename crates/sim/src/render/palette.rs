//! The renderer's palette: the colour of every kind of surface before camera effects, as RGB, and
//! its YUV under the same full-range BT.601 conversion that vision uses for RGB pictures.

use cmpack_field::FieldColor;
use cmpack_vision::rgb_to_yuv;
use serde::{Deserialize, Serialize};

/// The kinds of surface the renderer paints; each has one palette colour and one colour class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Surface {
    /// Field carpet.
    Carpet,
    /// Painted line.
    Line,
    /// Field wall.
    Wall,
    /// A marker's white base.
    MarkerBase,
    /// Pink marker band.
    Pink,
    /// Yellow goal or band.
    Yellow,
    /// Sky-blue goal or band.
    Cyan,
    /// Green marker band.
    MarkerGreen,
    /// The ball.
    Orange,
    /// Red uniform patch.
    Red,
    /// Blue uniform patch.
    Blue,
    /// A robot's body and lower legs.
    RobotBody,
    /// The floor beyond the walls.
    OuterFloor,
    /// The room above everything: what a ray that hits nothing sees.
    Sky,
}

impl Surface {
    /// Number of surface kinds.
    pub const COUNT: usize = 14;

    /// Every surface kind, in declaration order.
    pub const ALL: [Surface; Surface::COUNT] = [
        Surface::Carpet,
        Surface::Line,
        Surface::Wall,
        Surface::MarkerBase,
        Surface::Pink,
        Surface::Yellow,
        Surface::Cyan,
        Surface::MarkerGreen,
        Surface::Orange,
        Surface::Red,
        Surface::Blue,
        Surface::RobotBody,
        Surface::OuterFloor,
        Surface::Sky,
    ];

    /// The colour class a correct segmentation gives this surface.
    pub fn class(self) -> FieldColor {
        match self {
            Surface::Carpet | Surface::MarkerGreen => FieldColor::Green,
            Surface::Line | Surface::Wall | Surface::MarkerBase => FieldColor::White,
            Surface::Pink => FieldColor::Pink,
            Surface::Yellow => FieldColor::Yellow,
            Surface::Cyan => FieldColor::Cyan,
            Surface::Orange => FieldColor::Orange,
            Surface::Red => FieldColor::Red,
            Surface::Blue => FieldColor::Blue,
            Surface::RobotBody | Surface::OuterFloor | Surface::Sky => FieldColor::Background,
        }
    }

    /// The surface painted in a field colour (a band, a goal or a uniform of that class).
    pub fn painted(class: FieldColor) -> Surface {
        match class {
            FieldColor::Background => Surface::RobotBody,
            FieldColor::Orange => Surface::Orange,
            FieldColor::Pink => Surface::Pink,
            FieldColor::Yellow => Surface::Yellow,
            FieldColor::Cyan => Surface::Cyan,
            FieldColor::Green => Surface::MarkerGreen,
            FieldColor::White => Surface::MarkerBase,
            FieldColor::Red => Surface::Red,
            FieldColor::Blue => Surface::Blue,
        }
    }
}

/// The RGB colour (0..255 per channel) of every surface under the field's light, before the camera.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Palette {
    /// Field carpet.
    pub carpet: [u8; 3],
    /// Painted lines.
    pub line: [u8; 3],
    /// Field walls.
    pub wall: [u8; 3],
    /// Markers' white bases.
    pub marker_base: [u8; 3],
    /// Pink bands.
    pub pink: [u8; 3],
    /// Yellow goal and bands.
    pub yellow: [u8; 3],
    /// Sky-blue goal and bands.
    pub cyan: [u8; 3],
    /// Green bands.
    pub marker_green: [u8; 3],
    /// The ball.
    pub orange: [u8; 3],
    /// Red uniforms.
    pub red: [u8; 3],
    /// Blue uniforms.
    pub blue: [u8; 3],
    /// Robot bodies.
    pub robot_body: [u8; 3],
    /// Floor beyond the walls.
    pub outer_floor: [u8; 3],
    /// The room above.
    pub sky: [u8; 3],
}

impl Default for Palette {
    fn default() -> Self {
        Self {
            carpet: [40, 140, 60],
            line: [240, 240, 235],
            wall: [235, 235, 230],
            marker_base: [235, 235, 235],
            pink: [250, 95, 175],
            yellow: [235, 215, 0],
            cyan: [0, 165, 225],
            marker_green: [35, 150, 70],
            orange: [255, 110, 0],
            red: [200, 20, 35],
            blue: [25, 45, 175],
            robot_body: [55, 55, 60],
            outer_floor: [105, 90, 75],
            sky: [85, 88, 100],
        }
    }
}

impl Palette {
    /// The RGB colour of `surface`.
    pub fn rgb(&self, surface: Surface) -> [u8; 3] {
        match surface {
            Surface::Carpet => self.carpet,
            Surface::Line => self.line,
            Surface::Wall => self.wall,
            Surface::MarkerBase => self.marker_base,
            Surface::Pink => self.pink,
            Surface::Yellow => self.yellow,
            Surface::Cyan => self.cyan,
            Surface::MarkerGreen => self.marker_green,
            Surface::Orange => self.orange,
            Surface::Red => self.red,
            Surface::Blue => self.blue,
            Surface::RobotBody => self.robot_body,
            Surface::OuterFloor => self.outer_floor,
            Surface::Sky => self.sky,
        }
    }

    /// The YUV colour of `surface` (full-range BT.601, U and V centred on 128), as vision converts it.
    pub fn yuv(&self, surface: Surface) -> [f32; 3] {
        rgb_to_yuv(self.rgb(surface)).map(f32::from)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn palette_colours_keep_their_hue_in_yuv() {
        let palette = Palette::default();
        let [y, u, v] = palette.yuv(Surface::Orange);
        assert!(y > 100.0 && u < 100.0 && v > 180.0, "orange {y} {u} {v}");
        let [y, u, v] = palette.yuv(Surface::Cyan);
        assert!(u > 150.0 && v < 80.0, "cyan {y} {u} {v}");
        let [y, u, v] = palette.yuv(Surface::Line);
        assert!(y > 220.0 && (u - 128.0).abs() < 4.0 && (v - 128.0).abs() < 4.0, "white {y} {u} {v}");
    }

    #[test]
    fn every_field_class_has_a_painted_surface_of_that_class() {
        for class in FieldColor::ALL.into_iter().skip(1) {
            assert_eq!(Surface::painted(class).class(), class);
        }
    }
}
