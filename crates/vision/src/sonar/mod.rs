//! The visual sonar of the CMPack'02 report (section 1.4.1): scan lines from the base of the neck
//! along the ground at regular angles, projected into the image with the camera chain, and traced
//! through the colour map.

mod parameters;
mod scan_line;
mod trace;

pub use parameters::{SonarParameterError, SonarParameters, line_count};
pub use scan_line::{ScanLine, visible_scan_lines};
pub use trace::{LineRun, trace_line};
