//! The renderer's palette: the colour of every kind of surface before camera effects, as RGB,
//! and the BT.601 conversions between RGB and the camera's YUV.

use cmpack_field::ColourClass;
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
    pub fn class(self) -> ColourClass {
        match self {
            Surface::Carpet | Surface::MarkerGreen => ColourClass::Green,
            Surface::Line | Surface::Wall | Surface::MarkerBase => ColourClass::White,
            Surface::Pink => ColourClass::Pink,
            Surface::Yellow => ColourClass::Yellow,
            Surface::Cyan => ColourClass::Cyan,
            Surface::Orange => ColourClass::Orange,
            Surface::Red => ColourClass::Red,
            Surface::Blue => ColourClass::Blue,
            Surface::RobotBody | Surface::OuterFloor | Surface::Sky => ColourClass::Background,
        }
    }

    /// The surface painted in a field colour (a band, a goal or a uniform of that class).
    pub fn painted(class: ColourClass) -> Surface {
        match class {
            ColourClass::Background => Surface::RobotBody,
            ColourClass::Orange => Surface::Orange,
            ColourClass::Pink => Surface::Pink,
            ColourClass::Yellow => Surface::Yellow,
            ColourClass::Cyan => Surface::Cyan,
            ColourClass::Green => Surface::MarkerGreen,
            ColourClass::White => Surface::MarkerBase,
            ColourClass::Red => Surface::Red,
            ColourClass::Blue => Surface::Blue,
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

    /// The YUV colour of `surface` (BT.601, full range, U and V centred on 128), unquantised.
    pub fn yuv(&self, surface: Surface) -> [f32; 3] {
        rgb_to_yuv(self.rgb(surface))
    }
}

/// BT.601 full-range RGB to YUV, U and V offset by 128, unquantised.
pub fn rgb_to_yuv(rgb: [u8; 3]) -> [f32; 3] {
    let [r, g, b] = rgb.map(f32::from);
    let y = 0.299 * r + 0.587 * g + 0.114 * b;
    let u = 128.0 + 0.492 * (b - y);
    let v = 128.0 + 0.877 * (r - y);
    [y, u, v]
}

/// The inverse of [`rgb_to_yuv`], rounded and clamped to bytes.
pub fn yuv_to_rgb(yuv: [u8; 3]) -> [u8; 3] {
    let [y, u, v] = yuv.map(f32::from);
    let (u, v) = (u - 128.0, v - 128.0);
    let r = y + v / 0.877;
    let b = y + u / 0.492;
    let g = (y - 0.299 * r - 0.114 * b) / 0.587;
    [r, g, b].map(|channel| channel.round().clamp(0.0, 255.0) as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversion_round_trips_within_a_step_and_grey_has_neutral_chroma() {
        for surface in Surface::ALL {
            let rgb = Palette::default().rgb(surface);
            let yuv = rgb_to_yuv(rgb).map(|channel| channel.round().clamp(0.0, 255.0) as u8);
            let back = yuv_to_rgb(yuv);
            for (original, returned) in rgb.iter().zip(back) {
                assert!(i32::from(*original).abs_diff(i32::from(returned)) <= 2, "{surface:?}: {rgb:?} -> {back:?}");
            }
        }
        let grey = rgb_to_yuv([100, 100, 100]);
        assert!((grey[0] - 100.0).abs() < 1e-3 && (grey[1] - 128.0).abs() < 1e-3 && (grey[2] - 128.0).abs() < 1e-3);
    }

    #[test]
    fn every_field_class_has_a_painted_surface_of_that_class() {
        for class in ColourClass::ALL.into_iter().skip(1) {
            assert_eq!(Surface::painted(class).class(), class);
        }
    }
}
