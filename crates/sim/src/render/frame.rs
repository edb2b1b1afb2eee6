//! The renderer's images: the camera frame as planar Y, U, V, and the label image of colour classes and object ids.

use cmpack_vision::{YuvImage, yuv_to_rgb};

use crate::render::ObjectId;

/// A camera frame, planar: all Y bytes row by row, then all U, then all V, each `width * height` long.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct YuvFrame {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Luma plane.
    pub y: Vec<u8>,
    /// U (blue-difference) plane.
    pub u: Vec<u8>,
    /// V (red-difference) plane.
    pub v: Vec<u8>,
}

impl YuvFrame {
    /// A black frame (Y 0, neutral chroma).
    pub fn new(width: u32, height: u32) -> Self {
        let size = (width * height) as usize;
        Self { width, height, y: vec![0; size], u: vec![128; size], v: vec![128; size] }
    }

    /// The `(Y, U, V)` of pixel `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let index = (y * self.width + x) as usize;
        [self.y[index], self.u[index], self.v[index]]
    }

    /// The three planes one after the other, as the AIBO delivers them.
    pub fn planar_bytes(&self) -> Vec<u8> {
        [self.y.as_slice(), &self.u, &self.v].concat()
    }

    /// The frame as vision's image type, or vision's message when the planes do not match the size.
    pub fn to_yuv_image(&self) -> Result<YuvImage, String> {
        let (width, height) = (self.width as usize, self.height as usize);
        YuvImage::from_planes(width, height, &self.y, &self.u, &self.v)
    }

    /// The frame as packed RGB bytes (BT.601), row by row.
    pub fn to_rgb_bytes(&self) -> Vec<u8> {
        (0..self.y.len()).flat_map(|index| yuv_to_rgb([self.y[index], self.u[index], self.v[index]])).collect()
    }
}

/// Per pixel, the colour class index and the id of the object seen there.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LabelImage {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Colour class index per pixel, row by row.
    pub classes: Vec<u8>,
    /// Object id per pixel, row by row.
    pub objects: Vec<ObjectId>,
}

impl LabelImage {
    /// All background, all sky.
    pub fn new(width: u32, height: u32) -> Self {
        let size = (width * height) as usize;
        Self { width, height, classes: vec![0; size], objects: vec![0; size] }
    }

    /// The object id at pixel `(x, y)`.
    pub fn object_at(&self, x: u32, y: u32) -> ObjectId {
        self.objects[(y * self.width + x) as usize]
    }

    /// The colour class index at pixel `(x, y)`.
    pub fn class_at(&self, x: u32, y: u32) -> u8 {
        self.classes[(y * self.width + x) as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planes_come_in_y_u_v_order() {
        let mut frame = YuvFrame::new(2, 1);
        frame.y = vec![1, 2];
        assert_eq!(frame.planar_bytes(), vec![1, 2, 128, 128, 128, 128]);
        assert_eq!(frame.pixel(1, 0), [2, 128, 128]);
        assert_eq!(frame.to_rgb_bytes(), vec![1, 1, 1, 2, 2, 2]);
    }
}
