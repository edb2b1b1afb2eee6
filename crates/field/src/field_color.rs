//! The colors of the field that the whole system shares: what the renderer paints, what the
//! threshold table assigns and what vision segments (a `.col` file's lines describe how each is
//! shown and filtered: `cmpack_vision::ColorClassSpec`).

use serde::{Deserialize, Serialize};

/// A color of the field, as a color class: its index (`as u8`) is the value stored in label images
/// and threshold tables; index 0 is background, as in CMVision's `.col` files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[repr(u8)]
pub enum FieldColor {
    /// Anything that is none of the others (room, floor outside the field, robot bodies).
    Background = 0,
    /// The ball.
    Orange = 1,
    /// The band every marker has.
    Pink = 2,
    /// One goal and the markers at its end.
    Yellow = 3,
    /// The sky-blue goal and the markers at its end.
    Cyan = 4,
    /// The carpet and the halfway markers' second band (one colour, as in the CMPack'02 report).
    Green = 5,
    /// Lines, walls and the markers' bases.
    White = 6,
    /// One team's uniform.
    Red = 7,
    /// The other team's uniform.
    Blue = 8,
}

impl FieldColor {
    /// Every class, in index order.
    pub const ALL: [FieldColor; 9] = [
        FieldColor::Background,
        FieldColor::Orange,
        FieldColor::Pink,
        FieldColor::Yellow,
        FieldColor::Cyan,
        FieldColor::Green,
        FieldColor::White,
        FieldColor::Red,
        FieldColor::Blue,
    ];

    /// The class's index in label images and threshold tables.
    pub fn index(self) -> u8 {
        self as u8
    }

    /// The class with this index, if there is one.
    pub fn from_index(index: u8) -> Option<FieldColor> {
        FieldColor::ALL.get(usize::from(index)).copied()
    }

    /// The lowercase name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            FieldColor::Background => "background",
            FieldColor::Orange => "orange",
            FieldColor::Pink => "pink",
            FieldColor::Yellow => "yellow",
            FieldColor::Cyan => "cyan",
            FieldColor::Green => "green",
            FieldColor::White => "white",
            FieldColor::Red => "red",
            FieldColor::Blue => "blue",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_round_trip_and_background_is_zero() {
        for (position, class) in FieldColor::ALL.iter().enumerate() {
            assert_eq!(usize::from(class.index()), position);
            assert_eq!(FieldColor::from_index(class.index()), Some(*class));
        }
        assert_eq!(FieldColor::Background.index(), 0);
        assert_eq!(FieldColor::from_index(9), None);
    }

    #[test]
    fn serde_names_match_name() {
        for class in FieldColor::ALL {
            let text = serde_json_like(class);
            assert_eq!(text, class.name());
        }
    }

    fn serde_json_like(class: FieldColor) -> String {
        #[derive(Serialize)]
        struct Holder {
            class: FieldColor,
        }
        let text = toml::to_string(&Holder { class }).unwrap();
        text.trim().trim_start_matches("class = ").trim_matches('"').to_owned()
    }
}
