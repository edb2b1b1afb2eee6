//! The 2002 legged-league field as data (the design's section 4): carpet, walls, lines, goals,
//! the six two-band markers, the ball, the colour classes and the landmarks localization uses.
//! Built-in defaults, overridable from a TOML file; all lengths in metres, in the field frame.

mod dimensions;
mod field;
mod field_color;
mod landmark;
mod marker;

pub use dimensions::{Ball, Carpet, Goals, Lines, MarkerShape, Walls};
pub use field::{Field, FieldError, GoalEnd};
pub use field_color::FieldColor;
pub use landmark::{Landmark, LandmarkKind};
pub use marker::{DEFAULT_GOAL_END_MARKER_X, MarkerPlacement, default_markers};
