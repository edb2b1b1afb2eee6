//! Which colour-class indices the visual sonar reads: found by name in the colour classes.

use thiserror::Error;

use crate::low_level::color_classes::ColorClasses;

/// The class indices the sonar tells apart; every other class (background included) is an obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SonarColors {
    /// The carpet.
    pub green: u8,
    /// Walls and field lines.
    pub white: u8,
    /// The ball.
    pub orange: u8,
    /// The sky-blue goal.
    pub cyan: u8,
    /// The yellow goal.
    pub yellow: u8,
    /// Red uniforms.
    pub red: u8,
    /// Blue uniforms.
    pub blue: u8,
}

/// The colour classes lack one the sonar needs.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("the colour classes have no class named `{0}`, which the visual sonar needs")]
pub struct MissingColorClass(pub &'static str);

impl SonarColors {
    /// The classes called green, white, orange, cyan, yellow, red and blue.
    pub fn from_classes(classes: &ColorClasses) -> Result<Self, MissingColorClass> {
        let find = |name: &'static str| classes.index_of(name).ok_or(MissingColorClass(name));
        Ok(Self {
            green: find("green")?,
            white: find("white")?,
            orange: find("orange")?,
            cyan: find("cyan")?,
            yellow: find("yellow")?,
            red: find("red")?,
            blue: find("blue")?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::color_classes::ColorClassSpec;

    #[test]
    fn classes_are_found_by_name_and_a_missing_one_is_named() {
        let class =
            |name: &str| ColorClassSpec { name: name.into(), display_rgb: [0; 3], min_area: 1, merge_density: 1.0 };
        let names = ["background", "orange", "cyan", "yellow", "green", "white", "red", "blue"];
        let classes = ColorClasses::new(names.iter().map(|name| class(name)).collect());
        let colors = SonarColors::from_classes(&classes).unwrap();
        assert_eq!((colors.orange, colors.green, colors.blue), (1, 4, 7));
        let without_red =
            ColorClasses::new(names.iter().filter(|&&name| name != "red").map(|name| class(name)).collect());
        assert!(SonarColors::from_classes(&without_red).unwrap_err().to_string().contains("`red`"));
    }
}
