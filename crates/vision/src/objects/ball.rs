//! The ball detector of the CMPack'02 report: the most confident of the largest orange regions,
//! located by the ray through its centre meeting the plane at ball-centre height where it can be,
//! by its apparent size otherwise.

use cmpack_aibo::CameraModel;
use cmpack_field::FieldColor;
use cmpack_geometry::frames::{Image, Robot};
use cmpack_geometry::{Point2, Point3};

use crate::low_level::region::Region;
use crate::low_level::segmenter::Segmentation;
use crate::low_level::sort::RegionId;
use crate::objects::ball_filters::{
    circle_fill_confidence, divergence_confidence, fringe_confidence, passes_size_filter, squareness_confidence,
    surround_confidence,
};
use crate::objects::ring_histogram::ColorHistogram;
use crate::objects::view_geometry::{bearing_of_pixel, elevation_of_pixel};
use crate::objects::{BallParameters, VisualObject};

/// The ball's image circle as far as a region shows it: centre and diameter in pixels, allowing for
/// a ball cut by the image edge (the uncut side and the longer box side fix the circle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallCircle {
    /// Centre, image coordinates.
    pub centre: Point2<Image>,
    /// Diameter, pixels.
    pub diameter: f64,
}

impl BallCircle {
    /// The circle of `region` in a `width` x `height` image.
    pub fn of_region(region: &Region, width: usize, height: usize) -> Self {
        let (left, right) = (f64::from(region.x1), f64::from(region.x2) + 1.0);
        let (top, bottom) = (f64::from(region.y1), f64::from(region.y2) + 1.0);
        let diameter = (right - left).max(bottom - top);
        let centre_along = |low: f64, high: f64, cut_low: bool, cut_high: bool| match (cut_low, cut_high) {
            (true, false) => high - diameter / 2.0,
            (false, true) => low + diameter / 2.0,
            _ => (low + high) / 2.0,
        };
        let centre = Point2::new(
            centre_along(left, right, region.x1 == 0, usize::from(region.x2) + 1 >= width),
            centre_along(top, bottom, region.y1 == 0, usize::from(region.y2) + 1 >= height),
        );
        Self { centre, diameter }
    }
}

/// Whether `region`'s box touches the border of a `width` x `height` image.
pub fn touches_image_edge(region: &Region, width: usize, height: usize) -> bool {
    region.x1 == 0 || region.y1 == 0 || usize::from(region.x2) + 1 >= width || usize::from(region.y2) + 1 >= height
}

/// The ball centre from its apparent size: along the ray through the circle's centre, at the distance where
/// a sphere of `radius` subtends the circle's diameter.
pub fn ball_by_size(camera: &CameraModel, circle: &BallCircle, radius: f64) -> Option<Point3<Robot>> {
    let half = circle.diameter / 2.0;
    let left = camera.ray_through(&Point2::new(circle.centre.x - half, circle.centre.y)).direction;
    let right = camera.ray_through(&Point2::new(circle.centre.x + half, circle.centre.y)).direction;
    let half_angle = left.angle_between(&right) / 2.0;
    if half_angle <= 1e-9 {
        return None;
    }
    Some(camera.ray_through(&circle.centre).at(radius / half_angle.sin()))
}

/// The ball centre where the ray through the circle's centre meets the plane at ball-centre height.
pub fn ball_on_plane(camera: &CameraModel, circle: &BallCircle, radius: f64) -> Option<Point3<Robot>> {
    camera.point_on_plane(&circle.centre, radius)
}

/// Finds the ball in a segmentation.
#[derive(Debug, Clone, PartialEq)]
pub struct BallDetector {
    /// The filters' constants.
    pub parameters: BallParameters,
    /// The ball's radius, metres.
    pub radius: f64,
}

impl BallDetector {
    /// The most confident ball among the largest orange regions, if any is confident enough.
    pub fn detect(&self, segmentation: &Segmentation, camera: &CameraModel) -> Option<VisualObject> {
        let ids = segmentation.region_ids_of(FieldColor::Orange.index());
        ids.iter()
            .take(self.parameters.candidates)
            .filter_map(|&id| self.judge(segmentation, camera, id))
            .filter(|ball| ball.confidence >= self.parameters.min_confidence)
            .max_by(|a, b| a.confidence.total_cmp(&b.confidence))
    }

    /// One orange region judged as the ball: `None` if it fails the size filter, cannot be located,
    /// or is seen too far above the camera's horizontal.
    pub fn judge(&self, segmentation: &Segmentation, camera: &CameraModel, id: RegionId) -> Option<VisualObject> {
        let parameters = &self.parameters;
        let region = segmentation.region(id);
        if !passes_size_filter(region, parameters) {
            return None;
        }
        let (width, height) = (segmentation.width(), segmentation.height());
        let circle = BallCircle::of_region(region, width, height);
        if elevation_of_pixel(camera, &circle.centre) > parameters.max_elevation {
            return None;
        }
        let at_edge = touches_image_edge(region, width, height);
        let ring = ColorHistogram::of_ring(segmentation, region, parameters.ring_offset);
        let by_size = ball_by_size(camera, &circle, self.radius);
        let on_plane = ball_on_plane(camera, &circle, self.radius);
        let lens = camera.position_in_robot();
        let divergence = match (by_size, on_plane) {
            (Some(size), Some(plane)) => divergence_confidence((size - lens).norm(), (plane - lens).norm(), parameters),
            _ => 1.0,
        };
        let position = on_plane.or(by_size)?;
        let confidence = squareness_confidence(region, at_edge, parameters)
            * circle_fill_confidence(region, at_edge, parameters)
            * fringe_confidence(&ring, parameters)
            * surround_confidence(&ring, parameters)
            * divergence
            + f64::from(region.area) * parameters.confidence_per_pixel;
        let half = circle.diameter / 2.0;
        let left_angle = bearing_of_pixel(camera, &Point2::new(circle.centre.x - half, circle.centre.y));
        let right_angle = bearing_of_pixel(camera, &Point2::new(circle.centre.x + half, circle.centre.y));
        Some(VisualObject::new(position, left_angle, right_angle, confidence, vec![id]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::{full_frame_camera, segmentation_drawn};

    const RADIUS: f64 = 0.0425;

    fn detector() -> BallDetector {
        BallDetector { parameters: BallParameters::default(), radius: RADIUS }
    }

    /// The camera looking down at a ball at `ball`, drawn as its projected disc on green.
    fn scene(camera: &CameraModel, ball: Point3<Robot>) -> Segmentation {
        let centre = camera.project(&ball).unwrap();
        let edge = camera.project(&(ball + cmpack_geometry::Vector3::new(0.0, RADIUS, 0.0))).unwrap();
        let pixel_radius = (edge - centre).norm();
        let inside =
            move |x: usize, y: usize| (Point2::new(x as f64 + 0.5, y as f64 + 0.5) - centre).norm() <= pixel_radius;
        segmentation_drawn(176, 144, FieldColor::Green, &[(FieldColor::Orange, &inside)])
    }

    #[test]
    fn a_ball_on_the_field_is_found_where_it_lies_and_both_methods_agree() {
        let camera = full_frame_camera(-0.4, 0.2, 0.0);
        let ball = Point3::new(0.6, 0.1, RADIUS);
        let segmentation = scene(&camera, ball);
        let found = detector().detect(&segmentation, &camera).unwrap();
        assert!((found.position_in_robot - ball).norm() < 0.02, "{}", found.position_in_robot);
        assert!(found.confidence > 0.8, "{}", found.confidence);
        assert!(found.left_angle > found.bearing && found.bearing > found.right_angle);
        let circle = BallCircle::of_region(segmentation.region(found.region_ids[0]), 176, 144);
        let by_size = ball_by_size(&camera, &circle, RADIUS).unwrap();
        assert!((by_size - ball).norm() < 0.06, "{by_size}");
    }

    #[test]
    fn a_ball_cut_by_the_image_edge_keeps_its_diameter_and_its_centre_is_outside_the_box() {
        let rows = segmentation_drawn(
            20,
            20,
            FieldColor::Green,
            &[(FieldColor::Orange, &|x, y| {
                let (dx, dy) = (x as f64 + 0.5 - 2.0, y as f64 + 0.5 - 10.0);
                dx * dx + dy * dy <= 36.0
            })],
        );
        let region = rows.regions_of(FieldColor::Orange.index()).next().unwrap();
        assert!(touches_image_edge(region, 20, 20));
        let circle = BallCircle::of_region(region, 20, 20);
        assert!((circle.diameter - 12.0).abs() <= 1.0, "{}", circle.diameter);
        assert!((circle.centre.x - 2.0).abs() <= 1.0 && (circle.centre.y - 10.0).abs() <= 0.5, "{:?}", circle.centre);
    }

    #[test]
    fn orange_above_the_head_and_orange_too_small_are_not_balls() {
        let camera = full_frame_camera(0.5, 0.0, 0.0);
        let high = Point3::new(1.0, 0.0, 0.4);
        assert!(detector().detect(&scene(&camera, high), &camera).is_none());
        let camera = full_frame_camera(-0.3, 0.0, 0.0);
        let far = Point3::new(8.0, 0.0, RADIUS);
        assert!(detector().detect(&scene(&camera, far), &camera).is_none());
    }
}
