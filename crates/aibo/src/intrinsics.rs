//! The pinhole intrinsics of the design's section 3, from the image size and field of view.

use cmpack_geometry::frames::{Camera, Image};
use cmpack_geometry::{Point2, Point3, Vector3};
use serde::{Deserialize, Serialize};

use crate::HeadGeometry;

/// Focal lengths and image centre, pixels; the camera frame has +x along the optical axis, +y left, z up.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CameraIntrinsics {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Horizontal focal length `(W/2) / tan(hfov/2)`, pixels.
    pub fx: f64,
    /// Vertical focal length `(H/2) / tan(vfov/2)`, pixels.
    pub fy: f64,
}

impl CameraIntrinsics {
    /// The intrinsics of the camera described by `head`.
    pub fn from_head(head: &HeadGeometry) -> Self {
        let (width, height) = (f64::from(head.image_width), f64::from(head.image_height));
        Self {
            width: head.image_width,
            height: head.image_height,
            fx: (width / 2.0) / (head.horizontal_fov / 2.0).tan(),
            fy: (height / 2.0) / (head.vertical_fov / 2.0).tan(),
        }
    }

    /// Image centre x `W/2`, in continuous image coordinates.
    pub fn centre_u(&self) -> f64 {
        f64::from(self.width) / 2.0
    }

    /// Image centre y `H/2`, in continuous image coordinates.
    pub fn centre_v(&self) -> f64 {
        f64::from(self.height) / 2.0
    }

    /// Continuous image coordinates `(u, v)` of a camera-frame point, or `None` when it is not in
    /// front of the lens (`xc <= 0`).
    pub fn project(&self, point_in_camera: &Point3<Camera>) -> Option<Point2<Image>> {
        let (xc, yc, zc) = (point_in_camera.x, point_in_camera.y, point_in_camera.z);
        (xc > 0.0).then(|| Point2::new(self.centre_u() - self.fx * yc / xc, self.centre_v() - self.fy * zc / xc))
    }

    /// The camera-frame direction (with unit x component) of the ray through image point `(u, v)`.
    pub fn direction_in_camera(&self, image_point: &Point2<Image>) -> Vector3<Camera> {
        Vector3::new(1.0, -(image_point.x - self.centre_u()) / self.fx, -(image_point.y - self.centre_v()) / self.fy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_field_of_view_edges_fall_on_the_image_edges() {
        let head = HeadGeometry::default();
        let intrinsics = CameraIntrinsics::from_head(&head);
        let half = head.horizontal_fov / 2.0;
        let left_edge = intrinsics.project(&Point3::new(half.cos(), half.sin(), 0.0)).unwrap();
        assert!((left_edge.x - 0.0).abs() < 1e-9 && (left_edge.y - 72.0).abs() < 1e-9);
        let half = head.vertical_fov / 2.0;
        let bottom_edge = intrinsics.project(&Point3::new(half.cos(), 0.0, -half.sin())).unwrap();
        assert!((bottom_edge.y - 144.0).abs() < 1e-9);
        assert!(intrinsics.project(&Point3::new(-1.0, 0.0, 0.0)).is_none());
    }
}
