//! The 2002 legged-league field as data (the design's section 4): carpet, walls, lines, goals,
//! the six two-band markers, the ball, the colour classes and the landmarks localization uses.
//! Built-in defaults, overridable from a TOML file; all lengths in metres, in the field frame.

mod colour_class;
mod dimensions;
mod field;
mod landmark;
mod marker;

pub use colour_class::ColourClass;
pub use dimensions::{Ball, Carpet, Goals, Lines, MarkerShape, Walls};
pub use field::{Field, FieldError, GoalEnd};
pub use landmark::{Landmark, LandmarkKind};
pub use marker::{DEFAULT_GOAL_END_MARKER_X, MarkerPlacement, default_markers};
