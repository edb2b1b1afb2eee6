//! The goal detector of the CMPack'02 report: the largest region of each goal colour, its corners
//! found by the corner search, reported as three objects: the goal's centre and its left and right edges.

use cmpack_aibo::CameraModel;
use cmpack_field::FieldColor;
use cmpack_geometry::frames::Image;
use cmpack_geometry::{Point2, Point3, Vector2};

use crate::low_level::segmenter::Segmentation;
use crate::low_level::sort::RegionId;
use crate::objects::confidence::agreement_confidence;
use crate::objects::goal_corners::{
    BOTTOM_LEFT, BOTTOM_RIGHT, CornerSearchLimits, GoalCorners, TOP_LEFT, TOP_RIGHT, find_goal_corners, image_right_of,
};
use crate::objects::goal_filters::{
    clear_of_border, green_below_confidence, near_border, outside_confidence, ratio_confidence, verticality_confidence,
};
use crate::objects::view_geometry::{bearing_of_pixel, locate_vertical_segment};
use crate::objects::{GoalParameters, VisualObject};

/// The colours of the two goals.
pub const GOAL_COLOURS: [FieldColor; 2] = [FieldColor::Yellow, FieldColor::Cyan];

/// One goal seen: its centre and its two edges, each reported only if confident enough.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalPercept {
    /// The goal's colour.
    pub color: FieldColor,
    /// The goal's centre, at half the goal's height.
    pub center: Option<VisualObject>,
    /// The goal's left edge (seen from the robot), on the ground; an edge's left and right angles are its bearing.
    pub left_edge: Option<VisualObject>,
    /// The goal's right edge, on the ground.
    pub right_edge: Option<VisualObject>,
    /// The corners the objects were made from.
    pub corners: GoalCorners,
}

/// Which edge of the goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    Left,
    Right,
}

/// Finds the goals in a segmentation.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalDetector {
    /// The filters' constants.
    pub parameters: GoalParameters,
    /// The goal's height, metres.
    pub goal_height: f64,
}

impl GoalDetector {
    /// The goal of each colour whose largest region gives at least one confident object.
    pub fn detect(&self, segmentation: &Segmentation, camera: &CameraModel) -> Vec<GoalPercept> {
        GOAL_COLOURS
            .iter()
            .filter_map(|&colour| {
                let &id = segmentation.region_ids_of(colour.index()).first()?;
                self.judge(segmentation, camera, colour, id)
            })
            .collect()
    }

    /// One region judged as the goal of `colour`.
    pub fn judge(
        &self,
        segmentation: &Segmentation,
        camera: &CameraModel,
        colour: FieldColor,
        id: RegionId,
    ) -> Option<GoalPercept> {
        let parameters = &self.parameters;
        let region = segmentation.region(id);
        if region.area < parameters.min_area {
            return None;
        }
        let (cx, cy) = region.centroid();
        let centroid = Point2::new(cx, cy);
        let down = camera.image_down_direction(&centroid)?;
        let limits = CornerSearchLimits { scan_gap: parameters.scan_gap, diagonal_steps: parameters.diagonal_steps };
        let corners = find_goal_corners(segmentation, region, &down, &limits)?;
        let keep = |object: Option<VisualObject>| object.filter(|o| o.confidence >= parameters.min_confidence);
        let center = keep(self.center(segmentation, camera, &corners, &centroid, &down, id));
        let left_edge = keep(self.edge(segmentation, camera, &corners, &down, Side::Left, id));
        let right_edge = keep(self.edge(segmentation, camera, &corners, &down, Side::Right, id));
        if center.is_none() && left_edge.is_none() && right_edge.is_none() {
            return None;
        }
        Some(GoalPercept { color: colour, center, left_edge, right_edge, corners })
    }

    /// The centre: bearing from the centroid, distance from the height between a and b, confidence
    /// from the rectangle's ratio and the green beneath it, span from the left and right corners.
    fn center(
        &self,
        segmentation: &Segmentation,
        camera: &CameraModel,
        corners: &GoalCorners,
        centroid: &Point2<Image>,
        down: &Vector2<Image>,
        id: RegionId,
    ) -> Option<VisualObject> {
        let parameters = &self.parameters;
        let right = image_right_of(down);
        let [top_left, top_right, bottom_left, bottom_right] = corners.corners;
        let width = ((top_right - top_left).dot(&right) + (bottom_right - bottom_left).dot(&right)) / 2.0 + 1.0;
        let height = (corners.b - corners.a).dot(down) + 1.0;
        let green = green_below_confidence(segmentation, bottom_left, bottom_right, down, parameters).unwrap_or(1.0);
        let confidence = ratio_confidence(width, height, parameters) * green;
        let (top, bottom) = (corners.a - *down * 0.5, corners.b + *down * 0.5);
        let (width_px, height_px) = (segmentation.width(), segmentation.height());
        let cut = |point: &Point2<Image>| near_border(point, width_px, height_px, parameters.border_margin);
        let bottom_point = match (cut(&corners.a), cut(&corners.b)) {
            (false, false) => locate_vertical_segment(camera, &top, &bottom, self.goal_height)?,
            (true, false) => camera.point_on_plane(&bottom, 0.0)?,
            (_, true) => return None,
        };
        let lens = camera.position_in_robot();
        let distance = (bottom_point.x - lens.x).hypot(bottom_point.y - lens.y);
        let bearing = bearing_of_pixel(camera, centroid);
        let position =
            Point3::new(lens.x + distance * bearing.cos(), lens.y + distance * bearing.sin(), self.goal_height / 2.0);
        let left_angle = bearing_of_pixel(camera, &(top_left - right * 0.5));
        let right_angle = bearing_of_pixel(camera, &(top_right + right * 0.5));
        Some(VisualObject::new(position, left_angle, right_angle, confidence, vec![id]))
    }

    /// One edge: the product of the five filters; located from the vertical separation of the rays
    /// through its two corners, or, when the top corner may be cut off by the image's top, by the
    /// ray through the bottom corner meeting the ground.
    fn edge(
        &self,
        segmentation: &Segmentation,
        camera: &CameraModel,
        corners: &GoalCorners,
        down: &Vector2<Image>,
        side: Side,
        id: RegionId,
    ) -> Option<VisualObject> {
        let parameters = &self.parameters;
        let right = image_right_of(down);
        let (outward, top_index, bottom_index) = match side {
            Side::Left => (-right, TOP_LEFT, BOTTOM_LEFT),
            Side::Right => (right, TOP_RIGHT, BOTTOM_RIGHT),
        };
        let half_pixel = (outward - *down) * 0.5;
        let top = corners.corners[top_index] + half_pixel;
        let bottom = corners.corners[bottom_index] + outward * 0.5 + *down * 0.5;
        let (width, height) = (segmentation.width(), segmentation.height());
        if !clear_of_border(&top, &bottom, width, height, parameters.border_margin) {
            return None;
        }
        let on_ground = camera.point_on_plane(&bottom, 0.0)?;
        let top_cut = near_border(&corners.corners[top_index], width, height, parameters.border_margin);
        let lens = camera.position_in_robot();
        let ground_distance = (on_ground.x - lens.x).hypot(on_ground.y - lens.y);
        let (position, agreement) = match (top_cut, locate_vertical_segment(camera, &top, &bottom, self.goal_height)) {
            (false, Some(from_height)) => {
                let height_distance = (from_height.x - lens.x).hypot(from_height.y - lens.y);
                let agreement =
                    agreement_confidence(height_distance, ground_distance, parameters.distance_divergence_sigma);
                (Point3::new(from_height.x, from_height.y, 0.0), agreement)
            }
            _ => (on_ground, 1.0),
        };
        let green = green_below_confidence(segmentation, bottom, bottom, down, parameters).unwrap_or(0.0);
        let confidence = verticality_confidence(&top, &bottom, down, parameters)
            * outside_confidence(segmentation, top, bottom, &outward, segmentation.region(id).color, parameters)
            * green
            * agreement;
        let bearing = bearing_of_pixel(camera, &bottom);
        Some(VisualObject::new(position, bearing, bearing, confidence, vec![id]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::{full_frame_camera, segmentation_drawn};
    use cmpack_geometry::Vector3;
    use cmpack_geometry::frames::Robot;

    const HEIGHT: f64 = 0.3;

    fn detector() -> GoalDetector {
        GoalDetector { parameters: GoalParameters::default(), goal_height: HEIGHT }
    }

    /// A goal mouth 0.6 m wide facing the robot, as an upright yellow quadrilateral on green with white beside it.
    fn goal_scene(camera: &CameraModel, left_post: Point3<Robot>, right_post: Point3<Robot>) -> Segmentation {
        let up = Vector3::new(0.0, 0.0, HEIGHT);
        let project = |point: Point3<Robot>| camera.project(&point).unwrap();
        let (top_left, bottom_left) = (project(left_post + up), project(left_post));
        let (top_right, bottom_right) = (project(right_post + up), project(right_post));
        let horizon_y = camera.project(&Point3::new(10.0, 0.0, camera.position_in_robot().z)).unwrap().y;
        let below_top = move |u: f64, v: f64| {
            let t = (u - top_left.x) / (top_right.x - top_left.x);
            v >= top_left.y + t * (top_right.y - top_left.y)
        };
        let above_bottom = move |u: f64, v: f64| {
            let t = (u - bottom_left.x) / (bottom_right.x - bottom_left.x);
            v < bottom_left.y + t * (bottom_right.y - bottom_left.y)
        };
        let goal = move |x: usize, y: usize| {
            let (u, v) = (x as f64 + 0.5, y as f64 + 0.5);
            u >= top_left.x && u < top_right.x && below_top(u, v) && above_bottom(u, v)
        };
        let carpet = move |_x: usize, y: usize| y as f64 + 0.5 > horizon_y + 6.0;
        segmentation_drawn(176, 144, FieldColor::White, &[(FieldColor::Green, &carpet), (FieldColor::Yellow, &goal)])
    }

    #[test]
    fn a_goal_ahead_has_its_edges_and_centre_where_they_are() {
        let camera = full_frame_camera(cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE, 0.0, 0.0);
        let (left_post, right_post) = (Point3::new(1.8, 0.4, 0.0), Point3::new(1.8, -0.2, 0.0));
        let segmentation = goal_scene(&camera, left_post, right_post);
        let goals = detector().detect(&segmentation, &camera);
        assert_eq!(goals.len(), 1);
        let goal = &goals[0];
        assert_eq!(goal.color, FieldColor::Yellow);
        for (edge, post) in [(&goal.left_edge, left_post), (&goal.right_edge, right_post)] {
            let edge = edge.as_ref().expect("both edges are in view");
            let truth = post.y.atan2(post.x);
            assert!((edge.bearing - truth).abs() < 1f64.to_radians(), "{} vs {truth}", edge.bearing);
            let distance = post.x.hypot(post.y);
            assert!((edge.distance - distance).abs() < 0.08 * distance, "{} vs {distance}", edge.distance);
            assert!(edge.confidence > 0.5, "{}", edge.confidence);
        }
        let center = goal.center.as_ref().unwrap();
        assert!((center.bearing - 0.1f64.atan2(1.8)).abs() < 2f64.to_radians(), "{}", center.bearing);
        assert!((center.distance - 1.8).abs() < 0.15, "{}", center.distance);
        assert!(center.left_angle > center.bearing && center.bearing > center.right_angle);
    }

    #[test]
    fn a_goal_cut_by_the_image_side_has_no_edge_there() {
        let camera = full_frame_camera(cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE, 0.0, 0.0);
        let (left_post, right_post) = (Point3::new(1.0, 0.8, 0.0), Point3::new(1.0, 0.2, 0.0));
        let goal = detector().detect(&goal_scene(&camera, left_post, right_post), &camera).remove(0);
        assert!(goal.left_edge.is_none());
        let right = goal.right_edge.unwrap();
        assert!((right.bearing - 0.2f64.atan2(1.0)).abs() < 1f64.to_radians());
    }
}
