//! Where each shape can appear in the image: its box is projected once per frame (clipped at the lens
//! plane), and only the pixels of the rectangle around that projection test their rays against the shape.

use std::ops::RangeInclusive;

use cmpack_aibo::CameraIntrinsics;
use cmpack_geometry::frames::{Camera, Field};
use cmpack_geometry::{Isometry3, Point3};

use crate::render::shapes::Shape;

/// Camera-frame depth below which a box corner counts as behind the lens, metres.
const NEAR_PLANE: f64 = 1e-4;

/// A box's 12 edges, as index pairs of its corners in [`crate::render::shapes::Bounds::corners`]' order.
const EDGES: [(usize, usize); 12] =
    [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)];

/// The pixel rectangle of every shape in view, in shape order; reused from frame to frame.
#[derive(Debug, Clone, Default)]
pub struct ScreenRectangles {
    rectangles: Vec<(usize, [u32; 4])>,
}

impl ScreenRectangles {
    /// The rectangles of `shapes` for a camera with `intrinsics` at `camera_to_field`.
    pub fn fill(
        &mut self,
        shapes: &[Shape],
        camera_to_field: &Isometry3<Camera, Field>,
        intrinsics: &CameraIntrinsics,
    ) {
        self.rectangles.clear();
        self.rectangles.extend(shapes.iter().enumerate().filter_map(|(index, shape)| {
            pixel_rectangle(&shape.corners(), camera_to_field, intrinsics).map(|rectangle| (index, rectangle))
        }));
    }

    /// The shapes that may be seen in row `y`, in shape order, each with the columns where it may be.
    pub fn in_row(&self, y: u32) -> impl Iterator<Item = (usize, RangeInclusive<u32>)> + '_ {
        self.rectangles
            .iter()
            .filter(move |(_, [_, y0, _, y1])| (*y0..=*y1).contains(&y))
            .map(|&(index, [x0, _, x1, _])| (index, x0..=x1))
    }
}

/// The inclusive pixel rectangle `[x0, y0, x1, y1]` that holds the projection of the part of the
/// box with these `corners` in front of the lens, or `None` when none of it is in front or it
/// falls outside the image.
fn pixel_rectangle(
    corners: &[Point3<Field>; 8],
    camera_to_field: &Isometry3<Camera, Field>,
    intrinsics: &CameraIntrinsics,
) -> Option<[u32; 4]> {
    let corners = corners.map(|corner| camera_to_field.inverse_transform(corner));
    let mut extent = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
    let mut include = |point: &Point3<Camera>| {
        if let Some(image) = intrinsics.project(point) {
            extent = [extent[0].min(image.x), extent[1].min(image.y), extent[2].max(image.x), extent[3].max(image.y)];
        }
    };
    for corner in corners.iter().filter(|corner| corner.x >= NEAR_PLANE) {
        include(corner);
    }
    for (a, b) in EDGES {
        let (first, second) = (corners[a], corners[b]);
        if (first.x < NEAR_PLANE) != (second.x < NEAR_PLANE) {
            let share = (NEAR_PLANE - first.x) / (second.x - first.x);
            include(&(first + (second - first) * share));
        }
    }
    if extent[0] > extent[2] {
        return None;
    }
    let (width, height) = (f64::from(intrinsics.width), f64::from(intrinsics.height));
    if extent[2] < 0.0 || extent[3] < 0.0 || extent[0] >= width || extent[1] >= height {
        return None;
    }
    // A pixel is drawn from its centre, so the pixels whose areas the extent touches hold every
    // centre inside it; a hundredth of a pixel more covers rounding.
    let low = |value: f64| (value - 0.01).floor().max(0.0) as u32;
    let high = |value: f64, limit: f64| (value + 0.01).floor().min(limit - 1.0) as u32;
    Some([low(extent[0]), low(extent[1]), high(extent[2], width), high(extent[3], height)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::shapes::Bounds;
    use cmpack_aibo::HeadGeometry;

    #[test]
    fn a_box_ahead_covers_the_centre_a_box_behind_nothing_and_a_box_around_the_lens_everything() {
        let intrinsics = CameraIntrinsics::from_head(&HeadGeometry::default());
        let camera = Isometry3::identity();
        let ahead = Bounds { min: Point3::new(1.0, -0.1, -0.1), max: Point3::new(1.2, 0.1, 0.1) };
        let [x0, y0, x1, y1] = pixel_rectangle(&ahead.corners(), &camera, &intrinsics).unwrap();
        assert!(x0 < 88 && x1 > 88 && y0 < 72 && y1 > 72 && x0 > 50 && x1 < 126);
        let behind = Bounds { min: Point3::new(-1.2, -0.1, -0.1), max: Point3::new(-1.0, 0.1, 0.1) };
        assert!(pixel_rectangle(&behind.corners(), &camera, &intrinsics).is_none());
        let around = Bounds { min: Point3::new(-1.0, -1.0, -1.0), max: Point3::new(1.0, 1.0, 1.0) };
        assert_eq!(pixel_rectangle(&around.corners(), &camera, &intrinsics), Some([0, 0, 175, 143]));
    }
}
