//! Rendered perception: a scene drawn from its viewer's camera and run through the whole vision
//! (the shipped table's segmentation and every detector), with the buffers kept between frames.

use cmpack_field::Field;
use cmpack_vision::objects::{ObjectDetector, ObjectParameters, Percepts};
use cmpack_vision::{ColorSegmenter, Segmentation, SegmenterOptions};
use rand::Rng;

use crate::SimError;
use crate::render::{RenderParameters, Renderer, Scene, shipped_segmenter};

/// The renderer and the whole vision, set up.
pub struct RenderedPerception {
    renderer: Renderer,
    segmenter: ColorSegmenter,
    detector: ObjectDetector,
    segmentation: Segmentation,
}

impl RenderedPerception {
    /// The default renderer and the vision with the default detectors for `field`.
    pub fn new(field: &Field) -> Result<Self, SimError> {
        Ok(Self {
            renderer: Renderer::new(RenderParameters::default()),
            segmenter: shipped_segmenter(SegmenterOptions::default())?,
            detector: ObjectDetector::new(ObjectParameters::default(), field),
            segmentation: Segmentation::new(),
        })
    }

    /// What the vision reports on the frame the viewer of `scene` sees; `rng` drives the camera noise.
    pub fn perceive<R: Rng + ?Sized>(&mut self, scene: &Scene, rng: &mut R) -> Result<Percepts, SimError> {
        let view = self.renderer.render(scene, rng);
        let image = view.frame.to_yuv_image().map_err(SimError::Frame)?;
        self.segmenter.segment(&image, &mut self.segmentation);
        Ok(self.detector.detect(&self.segmentation, &view.camera))
    }
}
