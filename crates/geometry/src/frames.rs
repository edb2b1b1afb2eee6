//! The coordinate frames of the design's section 3, as zero-sized tags. A point, vector or
//! transform carries its frame as a type parameter, so mixing frames does not compile.

use std::fmt::Debug;

/// A coordinate frame: a zero-sized tag with a name for messages.
pub trait Frame: Debug + Clone + Copy + PartialEq + Eq + Default + Send + Sync + 'static {
    /// The frame's name, as the design writes it (`field`, `robot` ...).
    const NAME: &'static str;
}

macro_rules! frames {
    ($($(#[$doc:meta])* $tag:ident = $name:literal;)*) => {
        $(
            $(#[$doc])*
            #[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
            pub struct $tag;

            impl Frame for $tag {
                const NAME: &'static str = $name;
            }
        )*
    };
}

frames! {
    /// Origin at the centre spot, +x towards the goal this team attacks, +y to the left, z up.
    Field = "field";
    /// Origin on the ground directly under the base of the neck, +x where the body faces, +y left, z up.
    Robot = "robot";
    /// Origin at the lens, +x along the optical axis, +y left, z up, before the head joints.
    Camera = "camera";
    /// Pixels: (0, 0) is the top-left pixel's corner, x right, y down; a pixel's centre is at (x + 0.5, y + 0.5).
    Image = "image";
    /// A leg's frame: origin at the body centre, the body level, +x forward, +y left, z up.
    Body = "body";
    /// A frame fixed on the ground where a walk starts, in which the body's path is traced.
    Ground = "ground";
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_are_named_as_the_design_names_them() {
        assert_eq!([Field::NAME, Robot::NAME, Camera::NAME, Image::NAME], ["field", "robot", "camera", "image"]);
        assert_eq!(std::mem::size_of::<Robot>(), 0);
    }
}
