//! Where each shape can appear in the image: its box is projected once per frame (clipped at the lens
//! plane), and only the pixels inside that projection's outline (the convex hull of the projected
//! points, since the box is convex) test their rays against the shape, row by row; a rectangle
//! around the outline says which rows.

use std::ops::{Range, RangeInclusive};

use cmpack_aibo::CameraIntrinsics;
use cmpack_geometry::frames::{Camera, Field};
use cmpack_geometry::{Isometry3, Point3};

use crate::render::shapes::Shape;

/// Camera-frame depth below which a box corner counts as behind the lens, metres.
const NEAR_PLANE: f64 = 1e-4;

/// A box's 12 edges, as index pairs of its corners in [`crate::render::shapes::Bounds::corners`]' order.
const EDGES: [(usize, usize); 12] =
    [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)];

/// How far outside an outline, in pixels, a pixel centre is still tested (covers rounding).
const OUTLINE_MARGIN: f64 = 0.01;

/// Where one shape may be seen.
#[derive(Debug, Clone)]
struct ShapeOnScreen {
    /// The shape's index.
    index: usize,
    /// The inclusive pixel rectangle `[x0, y0, x1, y1]` around its outline.
    rectangle: [u32; 4],
    /// Its outline's corners, counter-clockwise, in the shared list.
    outline: Range<usize>,
    /// The least and greatest image y of the outline.
    outline_rows: (f64, f64),
}

/// The screen outline of every shape in view, in shape order; reused from frame to frame.
#[derive(Debug, Clone, Default)]
pub struct ScreenRectangles {
    shapes: Vec<ShapeOnScreen>,
    /// Every outline's corners (image coordinates), one outline after another.
    outline_corners: Vec<[f64; 2]>,
    /// The projected points of the shape being added.
    projected: Vec<[f64; 2]>,
}

impl ScreenRectangles {
    /// The rectangles of `shapes` for a camera with `intrinsics` at `camera_to_field`.
    pub fn fill(
        &mut self,
        shapes: &[Shape],
        camera_to_field: &Isometry3<Camera, Field>,
        intrinsics: &CameraIntrinsics,
    ) {
        self.shapes.clear();
        self.outline_corners.clear();
        for (index, shape) in shapes.iter().enumerate() {
            self.projected.clear();
            let Some(rectangle) = pixel_rectangle(&shape.corners(), camera_to_field, intrinsics, &mut self.projected)
            else {
                continue;
            };
            let start = self.outline_corners.len();
            convex_hull(&mut self.projected, &mut self.outline_corners);
            let outline = start..self.outline_corners.len();
            let outline_rows = self.outline_corners[outline.clone()]
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), corner| {
                    (low.min(corner[1]), high.max(corner[1]))
                });
            self.shapes.push(ShapeOnScreen { index, rectangle, outline, outline_rows });
        }
    }

    /// The shapes that may be seen in row `y`, in shape order, each with the columns where it may
    /// be: those whose pixel centres lie inside its outline, within the rectangle.
    pub fn in_row(&self, y: u32) -> impl Iterator<Item = (usize, RangeInclusive<u32>)> + '_ {
        let centre = f64::from(y) + 0.5;
        self.shapes.iter().filter(move |shape| (shape.rectangle[1]..=shape.rectangle[3]).contains(&y)).filter_map(
            move |shape| {
                let (left, right) =
                    outline_span(&self.outline_corners[shape.outline.clone()], shape.outline_rows, centre)?;
                let [x0, _, x1, _] = shape.rectangle;
                // Pixel x's centre is at x + 0.5.
                let low = (left - 0.5 - OUTLINE_MARGIN).ceil().max(f64::from(x0));
                let high = (right - 0.5 + OUTLINE_MARGIN).floor().min(f64::from(x1));
                (low <= high).then_some((shape.index, low as u32..=high as u32))
            },
        )
    }
}

/// The convex hull of `points` (sorted in place), counter-clockwise in image coordinates, appended
/// to `hull` (Andrew's monotone chain; collinear points left out).
fn convex_hull(points: &mut [[f64; 2]], hull: &mut Vec<[f64; 2]>) {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let start = hull.len();
    add_chain(points.iter(), hull);
    add_chain(points.iter().rev(), hull);
    if hull.len() == start && !points.is_empty() {
        hull.push(points[0]);
    }
}

/// One chain of the monotone chain hull, over `points` in order: the points where it turns left,
/// but its last, which starts the next chain.
fn add_chain<'a>(points: impl Iterator<Item = &'a [f64; 2]>, hull: &mut Vec<[f64; 2]>) {
    let turns_left =
        |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]) > 0.0;
    let chain_start = hull.len();
    for &point in points {
        while hull.len() >= chain_start + 2 && !turns_left(hull[hull.len() - 2], hull[hull.len() - 1], point) {
            hull.pop();
        }
        hull.push(point);
    }
    hull.pop();
}

/// The least and greatest image x of the outline `corners` (a convex polygon whose least and
/// greatest y are `rows`) at height `y`, or `None` when the outline does not reach within
/// [`OUTLINE_MARGIN`] of it.
fn outline_span(corners: &[[f64; 2]], (low, high): (f64, f64), y: f64) -> Option<(f64, f64)> {
    if y < low - OUTLINE_MARGIN || y > high + OUTLINE_MARGIN {
        return None;
    }
    let y = y.clamp(low, high);
    let mut span = (f64::INFINITY, f64::NEG_INFINITY);
    let mut include = |x: f64| span = (span.0.min(x), span.1.max(x));
    let next_corners = corners.iter().skip(1).chain(corners.first());
    for (&[ax, ay], &[bx, by]) in corners.iter().zip(next_corners) {
        if ay == y {
            include(ax);
        }
        if (ay < y) != (by < y) {
            include(ax + (bx - ax) * (y - ay) / (by - ay));
        }
    }
    (span.0 <= span.1).then_some(span)
}

/// The inclusive pixel rectangle `[x0, y0, x1, y1]` that holds the projection of the part of the
/// box with these `corners` in front of the lens, or `None` when none of it is in front or it
/// falls outside the image; the projected points, whose convex hull that projection is, go to
/// `projected`.
fn pixel_rectangle(
    corners: &[Point3<Field>; 8],
    camera_to_field: &Isometry3<Camera, Field>,
    intrinsics: &CameraIntrinsics,
    projected: &mut Vec<[f64; 2]>,
) -> Option<[u32; 4]> {
    let corners = corners.map(|corner| camera_to_field.inverse_transform(corner));
    let mut extent = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
    let mut include = |point: &Point3<Camera>| {
        if let Some(image) = intrinsics.project(point) {
            extent = [extent[0].min(image.x), extent[1].min(image.y), extent[2].max(image.x), extent[3].max(image.y)];
            projected.push([image.x, image.y]);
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
        let mut projected = Vec::new();
        let [x0, y0, x1, y1] = pixel_rectangle(&ahead.corners(), &camera, &intrinsics, &mut projected).unwrap();
        assert!(x0 < 88 && x1 > 88 && y0 < 72 && y1 > 72 && x0 > 50 && x1 < 126);
        let behind = Bounds { min: Point3::new(-1.2, -0.1, -0.1), max: Point3::new(-1.0, 0.1, 0.1) };
        assert!(pixel_rectangle(&behind.corners(), &camera, &intrinsics, &mut projected).is_none());
        let around = Bounds { min: Point3::new(-1.0, -1.0, -1.0), max: Point3::new(1.0, 1.0, 1.0) };
        assert_eq!(pixel_rectangle(&around.corners(), &camera, &intrinsics, &mut projected), Some([0, 0, 175, 143]));
    }
}
