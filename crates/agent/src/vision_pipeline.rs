//! The robot's whole vision on a camera frame: the low level (colour segmentation), the object
//! detectors and the visual sonar, with the buffers they reuse from frame to frame.

use cmpack_aibo::CameraModel;
use cmpack_field::Field;
use cmpack_vision::objects::{ObjectDetector, ObjectParameters, Percepts};
use cmpack_vision::sonar::{SonarError, SonarLine, SonarParameters, VisualSonar};
use cmpack_vision::{ColorSegmenter, Segmentation, YuvImage};

/// Segmenter, detectors and sonar, set up for one field.
#[derive(Debug)]
pub struct VisionPipeline {
    segmenter: ColorSegmenter,
    detector: ObjectDetector,
    sonar: VisualSonar,
    segmentation: Segmentation,
}

impl VisionPipeline {
    /// The vision with `segmenter`'s threshold table, the detectors' and the sonar's constants, for `field`.
    pub fn new(
        segmenter: ColorSegmenter,
        objects: ObjectParameters,
        sonar: SonarParameters,
        field: &Field,
    ) -> Result<Self, SonarError> {
        let sonar = VisualSonar::new(sonar, segmenter.classes())?;
        Ok(Self { detector: ObjectDetector::new(objects, field), segmenter, sonar, segmentation: Segmentation::new() })
    }

    /// The last frame's segmentation: its colour-class map, runs and regions.
    pub fn segmentation(&self) -> &Segmentation {
        &self.segmentation
    }

    /// Everything `image`, seen through `camera`, shows, and the sonar's lines.
    pub fn see(&mut self, image: &YuvImage, camera: &CameraModel) -> (Percepts, &[SonarLine]) {
        self.segmenter.segment(image, &mut self.segmentation);
        let percepts = self.detector.detect(&self.segmentation, camera);
        (percepts, self.sonar.observe(camera, &self.segmentation))
    }
}
