//! The colour classes the whole system shares: what the renderer paints, what the threshold
//! table assigns and what vision segments.

use serde::{Deserialize, Serialize};

/// A colour class. Its index (`as u8`) is the value stored in label images and threshold tables;
/// index 0 is background, as in CMVision's `.col` files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[repr(u8)]
pub enum ColourClass {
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

impl ColourClass {
    /// Every class, in index order.
    pub const ALL: [ColourClass; 9] = [
        ColourClass::Background,
        ColourClass::Orange,
        ColourClass::Pink,
        ColourClass::Yellow,
        ColourClass::Cyan,
        ColourClass::Green,
        ColourClass::White,
        ColourClass::Red,
        ColourClass::Blue,
    ];

    /// The class's index in label images and threshold tables.
    pub fn index(self) -> u8 {
        self as u8
    }

    /// The class with this index, if there is one.
    pub fn from_index(index: u8) -> Option<ColourClass> {
        ColourClass::ALL.get(usize::from(index)).copied()
    }

    /// The lowercase name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ColourClass::Background => "background",
            ColourClass::Orange => "orange",
            ColourClass::Pink => "pink",
            ColourClass::Yellow => "yellow",
            ColourClass::Cyan => "cyan",
            ColourClass::Green => "green",
            ColourClass::White => "white",
            ColourClass::Red => "red",
            ColourClass::Blue => "blue",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_round_trip_and_background_is_zero() {
        for (position, class) in ColourClass::ALL.iter().enumerate() {
            assert_eq!(usize::from(class.index()), position);
            assert_eq!(ColourClass::from_index(class.index()), Some(*class));
        }
        assert_eq!(ColourClass::Background.index(), 0);
        assert_eq!(ColourClass::from_index(9), None);
    }

    #[test]
    fn serde_names_match_name() {
        for class in ColourClass::ALL {
            let text = serde_json_like(class);
            assert_eq!(text, class.name());
        }
    }

    fn serde_json_like(class: ColourClass) -> String {
        #[derive(Serialize)]
        struct Holder {
            class: ColourClass,
        }
        let text = toml::to_string(&Holder { class }).unwrap();
        text.trim().trim_start_matches("class = ").trim_matches('"').to_owned()
    }
}
