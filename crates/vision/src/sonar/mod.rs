//! The visual sonar of the CMPack'02 report (section 1.4.1): scan lines from the base of the neck
//! along the ground at regular angles, projected into the image with the camera chain, traced
//! through the colour map and read for the distance to walls, field lines, robots, the ball and goals.

mod colors;
mod line_objects;
mod parameters;
mod scan_line;
mod trace;
mod visual_sonar;

pub use colors::{MissingColorClass, SonarColors};
pub use line_objects::{LineObjects, SonarObject, SonarObjectKind, StretchBuffer, line_objects};
pub use parameters::{SonarParameterError, SonarParameters, line_count};
pub use scan_line::{ScanLine, visible_scan_lines};
pub use trace::{LineRun, trace_line};
pub use visual_sonar::{SonarError, SonarLine, VisualSonar};
