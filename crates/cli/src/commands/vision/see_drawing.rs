//! `cmpack see --draw`: the frame, enlarged, with what the high-level vision found drawn over it:
//! the ball's circle box, each marker's bands, each goal's four corners with its edges, and each
//! robot's patches, in the colour of what they are.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Image;
use cmpack_vision::objects::Percepts;
use cmpack_vision::{Region, Segmentation};

/// How many picture pixels a frame pixel becomes on a side.
pub const DRAWING_SCALE: usize = 3;

/// An RGB picture being drawn on.
#[derive(Debug, Clone)]
pub struct Drawing {
    /// Width, pixels.
    pub width: usize,
    /// Height, pixels.
    pub height: usize,
    /// Interleaved RGB.
    pub rgb: Vec<u8>,
}

impl Drawing {
    /// The frame `rgb` (`width` x `height`) enlarged by [`DRAWING_SCALE`].
    pub fn enlarged(width: usize, height: usize, rgb: &[u8]) -> Self {
        let (big_width, big_height) = (width * DRAWING_SCALE, height * DRAWING_SCALE);
        let mut big = Vec::with_capacity(big_width * big_height * 3);
        for y in 0..big_height {
            for x in 0..big_width {
                let source = ((y / DRAWING_SCALE) * width + x / DRAWING_SCALE) * 3;
                big.extend_from_slice(&rgb[source..source + 3]);
            }
        }
        Self { width: big_width, height: big_height, rgb: big }
    }

    fn plot(&mut self, x: i64, y: i64, colour: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height {
            let index = (y as usize * self.width + x as usize) * 3;
            self.rgb[index..index + 3].copy_from_slice(&colour);
        }
    }

    /// A line between two frame points (image coordinates).
    pub fn line(&mut self, from: Point2<Image>, to: Point2<Image>, colour: [u8; 3]) {
        let scale = DRAWING_SCALE as f64;
        // The drawing's pixels are the image's enlarged: a space of their own.
        let (from, to) = (from.inner * scale, to.inner * scale);
        let steps = (to - from).norm().ceil().max(1.0) as u32;
        for step in 0..=steps {
            let point = from + (to - from) * (f64::from(step) / f64::from(steps));
            self.plot(point.x.floor() as i64, point.y.floor() as i64, colour);
        }
    }

    /// The outline of a region's box.
    pub fn region_box(&mut self, region: &Region, colour: [u8; 3]) {
        let (left, top) = (f64::from(region.x1), f64::from(region.y1));
        let (right, bottom) = (f64::from(region.x2) + 1.0, f64::from(region.y2) + 1.0);
        let corners =
            [Point2::new(left, top), Point2::new(right, top), Point2::new(right, bottom), Point2::new(left, bottom)];
        for index in 0..4 {
            self.line(corners[index], corners[(index + 1) % 4], colour);
        }
    }

    /// A small cross at a frame point.
    pub fn cross(&mut self, at: Point2<Image>, colour: [u8; 3]) {
        let arm = 1.5;
        self.line(Point2::new(at.x - arm, at.y), Point2::new(at.x + arm, at.y), colour);
        self.line(Point2::new(at.x, at.y - arm), Point2::new(at.x, at.y + arm), colour);
    }
}

const BALL: [u8; 3] = [255, 140, 0];
const MARKER: [u8; 3] = [255, 0, 255];
const GOAL: [u8; 3] = [255, 255, 255];
const EDGE: [u8; 3] = [0, 255, 0];
const ROBOT: [u8; 3] = [255, 255, 0];

/// Draws every percept over the drawing of its frame.
pub fn draw_percepts(drawing: &mut Drawing, segmentation: &Segmentation, percepts: &Percepts) {
    if let Some(ball) = &percepts.ball {
        for &id in &ball.region_ids {
            drawing.region_box(segmentation.region(id), BALL);
        }
    }
    for marker in &percepts.markers {
        for &id in &marker.object.region_ids {
            drawing.region_box(segmentation.region(id), MARKER);
        }
    }
    for goal in &percepts.goals {
        let [top_left, top_right, bottom_left, bottom_right] = goal.corners.corners;
        for corner in goal.corners.corners {
            drawing.cross(corner, GOAL);
        }
        if let Some(center) = &goal.center {
            for &id in &center.region_ids {
                let (x, y) = segmentation.region(id).centroid();
                drawing.cross(Point2::new(x, y), GOAL);
            }
        }
        if goal.left_edge.is_some() {
            drawing.line(top_left, bottom_left, EDGE);
        }
        if goal.right_edge.is_some() {
            drawing.line(top_right, bottom_right, EDGE);
        }
    }
    for robot in &percepts.robots {
        for &id in &robot.object.region_ids {
            drawing.region_box(segmentation.region(id), ROBOT);
        }
    }
}
