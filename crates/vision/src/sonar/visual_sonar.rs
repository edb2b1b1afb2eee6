//! The visual sonar of one frame: the visible scan lines of the camera, each traced through the
//! colour map and read for what it shows.

use cmpack_aibo::CameraModel;

use crate::low_level::color_classes::ColorClasses;
use crate::low_level::segmenter::Segmentation;
use crate::sonar::{
    LineObjects, LineRun, MissingColorClass, ScanLine, SonarColors, SonarParameterError, SonarParameters,
    StretchBuffer, line_objects, trace_line, visible_scan_lines,
};

/// One visible scan line and what it shows.
#[derive(Debug, Clone, PartialEq)]
pub struct SonarLine {
    /// The line: its angle and where it lies in the image.
    pub line: ScanLine,
    /// What was found along it.
    pub objects: LineObjects,
}

/// A visual sonar that cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SonarError {
    /// A parameter is out of range.
    #[error(transparent)]
    Parameter(#[from] SonarParameterError),
    /// A colour class is missing.
    #[error(transparent)]
    Color(#[from] MissingColorClass),
}

/// The visual sonar, with its working memory kept from frame to frame.
#[derive(Debug, Clone)]
pub struct VisualSonar {
    parameters: SonarParameters,
    colors: SonarColors,
    scan_lines: Vec<ScanLine>,
    runs: Vec<LineRun>,
    stretches: StretchBuffer,
    lines: Vec<SonarLine>,
}

impl VisualSonar {
    /// A sonar with checked parameters, reading the colour classes it needs from `classes`.
    pub fn new(parameters: SonarParameters, classes: &ColorClasses) -> Result<Self, SonarError> {
        parameters.validate()?;
        Ok(Self {
            parameters,
            colors: SonarColors::from_classes(classes)?,
            scan_lines: Vec::new(),
            runs: Vec::new(),
            stretches: StretchBuffer::default(),
            lines: Vec::new(),
        })
    }

    /// The lines of the frame whose camera is `camera` and whose segmentation is `segmentation`.
    pub fn observe(&mut self, camera: &CameraModel, segmentation: &Segmentation) -> &[SonarLine] {
        visible_scan_lines(camera, &self.parameters, &mut self.scan_lines);
        self.lines.clear();
        let (map, width, height) = (segmentation.color_map(), segmentation.width(), segmentation.height());
        for line in &self.scan_lines {
            trace_line(line, map, width, height, &mut self.runs);
            if let Some(objects) = line_objects(&self.runs, &self.colors, &self.parameters, &mut self.stretches) {
                self.lines.push(SonarLine { line: *line, objects });
            }
        }
        &self.lines
    }
}
