//! Scoring one rendered frame's percepts against its truth, per kind of object (see the module
//! [`vision_eval`](crate::vision_eval) for what counts as eligible and what as false).

use cmpack_field::{Field, GoalEnd};
use cmpack_geometry::frames::{self, Image, Robot};
use cmpack_geometry::{Isometry2, Point2, Point3, Vector3};
use cmpack_vision::objects::{Percepts, VisualObject};

use crate::render::{ObjectKind, ObjectTruth, RenderedView, Scene, Team, ViewTruth};
use crate::vision_eval::Tally;

/// The least visible pixels of a ball that must be found.
const BALL_MIN_PIXELS: u32 = 30;
/// Ball errors are measured within this distance, metres.
const BALL_ERROR_RANGE: f64 = 1.5;
/// The least visible uniform pixels of a robot that must be found.
const ROBOT_MIN_PIXELS: u32 = 30;
/// The least visible pixels of a goal whose centre must be found.
const GOAL_MIN_PIXELS: u32 = 200;
/// A report this close in bearing to a truth object is taken to be of it, radians.
const MATCH_BEARING: f64 = 0.1745;
/// A marker band is fully visible if its pixels fill at least this much of its box (off the image border).
const FULL_BAND_FILL: f64 = 0.8;
/// How far inside a goal corner its label is checked, pixels.
const CORNER_INSET: f64 = 2.0;

/// The tallies of every kind of object.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct VisionScores {
    /// The ball.
    pub ball: Tally,
    /// The markers.
    pub markers: Tally,
    /// The goal edges (both sides, both goals).
    pub goal_edges: Tally,
    /// The goal centres.
    pub goal_centres: Tally,
    /// The robots.
    pub robots: Tally,
}

fn ground_distance_and_bearing(point: &Point3<Robot>) -> (f64, f64) {
    (point.x.hypot(point.y), point.y.atan2(point.x))
}

fn found(object: &VisualObject) -> (f64, f64) {
    (object.distance, object.bearing)
}

fn truth_point(object: &ObjectTruth) -> Option<Point3<Robot>> {
    object.position_in_robot.map(|[x, y, z]| Point3::new(x, y, z))
}

fn off_border(object: &ObjectTruth, width: u32, height: u32) -> bool {
    let [x_min, y_min, x_max, y_max] = object.pixel_box;
    x_min > 0 && y_min > 0 && x_max + 1 < width && y_max + 1 < height
}

fn fully_visible(object: &ObjectTruth, width: u32, height: u32) -> bool {
    let [x_min, y_min, x_max, y_max] = object.pixel_box;
    let box_area = f64::from(x_max - x_min + 1) * f64::from(y_max - y_min + 1);
    off_border(object, width, height) && f64::from(object.pixel_count) >= FULL_BAND_FILL * box_area
}

impl VisionScores {
    /// Scores one frame.
    pub fn add_frame(&mut self, scene: &Scene, view: &RenderedView, truth: &ViewTruth, percepts: &Percepts) {
        self.add_ball(truth, percepts);
        self.add_markers(view, truth, percepts);
        self.add_goals(scene, view, truth, percepts);
        self.add_robots(scene, view, truth, percepts);
    }

    fn add_ball(&mut self, truth: &ViewTruth, percepts: &Percepts) {
        let visible = truth.object("ball").filter(|ball| ball.pixel_count > 0);
        match visible {
            None => {
                self.ball.negatives += 1;
                self.ball.false_positives += u32::from(percepts.ball.is_some());
            }
            Some(ball) if ball.pixel_count >= BALL_MIN_PIXELS => {
                self.ball.eligible += 1;
                let (Some(seen), Some(point)) = (&percepts.ball, truth_point(ball)) else { return };
                self.ball.detected += 1;
                let true_place = ground_distance_and_bearing(&point);
                if true_place.0 <= BALL_ERROR_RANGE {
                    self.ball.add_errors(found(seen), true_place);
                }
            }
            Some(_) => {}
        }
    }

    fn add_markers(&mut self, view: &RenderedView, truth: &ViewTruth, percepts: &Percepts) {
        let (width, height) = (view.labels.width, view.labels.height);
        let bands = |marker: usize| {
            let band = |top: bool| {
                truth.objects.iter().find(|o| o.kind == ObjectKind::MarkerBand { marker, top } && o.pixel_count > 0)
            };
            (band(true), band(false))
        };
        let marker_count = truth
            .objects
            .iter()
            .filter_map(|o| if let ObjectKind::MarkerBand { marker, .. } = o.kind { Some(marker + 1) } else { None })
            .max()
            .unwrap_or(0);
        let mut visible: Vec<(usize, (f64, f64), bool)> = Vec::new();
        for marker in 0..marker_count {
            let (top, bottom) = bands(marker);
            let Some(point) = top.or(bottom).and_then(truth_point) else { continue };
            let full = matches!((top, bottom), (Some(t), Some(b)) if fully_visible(t, width, height) && fully_visible(b, width, height));
            visible.push((marker, ground_distance_and_bearing(&point), full));
        }
        let mut found_markers = vec![false; marker_count];
        for percept in &percepts.markers {
            self.markers.negatives += 1;
            let nearest = visible.iter().min_by(|a, b| {
                let off = |place: &(f64, f64)| cmpack_geometry::angle_difference(percept.object.bearing, place.1).abs();
                off(&a.1).total_cmp(&off(&b.1))
            });
            match nearest {
                Some(&(marker, place, full))
                    if cmpack_geometry::angle_difference(percept.object.bearing, place.1).abs() < MATCH_BEARING =>
                {
                    if full && !found_markers[marker] {
                        found_markers[marker] = true;
                        self.markers.add_errors(found(&percept.object), place);
                        self.markers.identities_checked += 1;
                        self.markers.identities_right += u32::from(percept.marker_index == Some(marker));
                    }
                }
                _ => self.markers.false_positives += 1,
            }
        }
        for &(marker, _, full) in &visible {
            if full {
                self.markers.eligible += 1;
                self.markers.detected += u32::from(found_markers[marker]);
            }
        }
    }

    fn add_goals(&mut self, scene: &Scene, view: &RenderedView, truth: &ViewTruth, percepts: &Percepts) {
        let field = scene.field();
        let robot_to_field = scene.viewer().robot_to_field;
        for end in GoalEnd::BOTH {
            let colour = field.goal_colour(end);
            let goal_truth = truth.objects.iter().find(|o| o.kind == ObjectKind::Goal { end });
            let percept = percepts.goals.iter().find(|goal| goal.color == colour);
            let pixels = goal_truth.map_or(0, |goal| goal.pixel_count);
            if pixels >= GOAL_MIN_PIXELS
                && let Some(point) = goal_truth.and_then(truth_point)
            {
                self.goal_centres.eligible += 1;
                if let Some(centre) = percept.and_then(|goal| goal.center.as_ref()) {
                    self.goal_centres.detected += 1;
                    self.goal_centres.add_errors(found(centre), ground_distance_and_bearing(&point));
                }
            }
            if pixels == 0 {
                self.goal_centres.negatives += 1;
                self.goal_centres.false_positives += u32::from(percept.is_some_and(|goal| goal.center.is_some()));
            }
            let Some(goal_id) = goal_truth.map(|goal| goal.id) else {
                if let Some(goal) = percept {
                    let reported = u32::from(goal.left_edge.is_some()) + u32::from(goal.right_edge.is_some());
                    self.goal_edges.negatives += reported;
                    self.goal_edges.false_positives += reported;
                }
                continue;
            };
            let posts = goal_posts_in_robot(field, end, &robot_to_field);
            for (side, post) in posts.iter().enumerate() {
                let edge =
                    percept.and_then(|goal| if side == 0 { goal.left_edge.as_ref() } else { goal.right_edge.as_ref() });
                let place = ground_distance_and_bearing(post);
                let eligible = corners_visible(view, post, &posts[1 - side], field.goals.height, goal_id);
                if eligible {
                    self.goal_edges.eligible += 1;
                }
                let Some(edge) = edge else { continue };
                self.goal_edges.negatives += 1;
                let right_place = cmpack_geometry::angle_difference(edge.bearing, place.1).abs() < MATCH_BEARING / 2.0;
                if !right_place {
                    self.goal_edges.false_positives += 1;
                } else if eligible {
                    self.goal_edges.detected += 1;
                    self.goal_edges.add_errors(found(edge), place);
                }
            }
        }
    }

    fn add_robots(&mut self, scene: &Scene, view: &RenderedView, truth: &ViewTruth, percepts: &Percepts) {
        struct Visible {
            team: Team,
            place: (f64, f64),
            span: (f64, f64),
            eligible: bool,
            matched: bool,
        }
        let mut visible: Vec<Visible> = Vec::new();
        for object in &truth.objects {
            let ObjectKind::RobotUniform { robot } = object.kind else { continue };
            let (Some(placement), Some(point)) = (scene.robots().get(robot), truth_point(object)) else { continue };
            visible.push(Visible {
                team: placement.team,
                place: ground_distance_and_bearing(&point),
                span: bearing_span(view, object),
                eligible: object.pixel_count >= ROBOT_MIN_PIXELS,
                matched: false,
            });
        }
        for percept in &percepts.robots {
            self.robots.negatives += 1;
            let team = if percept.team == cmpack_field::FieldColor::Red { Team::Red } else { Team::Blue };
            let bearing = percept.object.bearing;
            let outside = |candidate: &Visible| {
                let (left, right) = candidate.span;
                let beyond_left = cmpack_geometry::angle_difference(bearing, left);
                let beyond_right = cmpack_geometry::angle_difference(right, bearing);
                beyond_left.max(beyond_right).max(0.0)
            };
            let nearest = visible
                .iter_mut()
                .filter(|candidate| candidate.team == team && outside(candidate) < MATCH_BEARING / 2.0)
                .min_by(|a, b| outside(a).total_cmp(&outside(b)));
            match nearest {
                Some(candidate) => {
                    if candidate.eligible && !candidate.matched {
                        self.robots.add_errors(found(&percept.object), candidate.place);
                    }
                    candidate.matched = true;
                }
                None => self.robots.false_positives += 1,
            }
        }
        for candidate in visible {
            if candidate.eligible {
                self.robots.eligible += 1;
                self.robots.detected += u32::from(candidate.matched);
            }
        }
    }
}

/// The bearings, from the camera, of the left and right sides of an object's pixel box at its middle row.
fn bearing_span(view: &RenderedView, object: &ObjectTruth) -> (f64, f64) {
    let [x_min, y_min, x_max, y_max] = object.pixel_box.map(f64::from);
    let row = (y_min + y_max + 1.0) / 2.0;
    let bearing = |x: f64| {
        let direction = view.camera.ray_through(&Point2::new(x, row)).direction;
        direction.y.atan2(direction.x)
    };
    (bearing(x_min), bearing(x_max + 1.0))
}

/// The bottoms of a goal's two posts in the robot frame: the one seen on the left first.
fn goal_posts_in_robot(
    field: &Field,
    end: GoalEnd,
    robot_to_field: &Isometry2<Robot, frames::Field>,
) -> [Point3<Robot>; 2] {
    let field_to_robot = robot_to_field.inverse();
    let x = end.x_sign() * field.half_length();
    let half_width = field.goals.width / 2.0;
    let [a, b] = [half_width, -half_width].map(|y| (field_to_robot * Point2::new(x, y)).with_z(0.0));
    if a.y.atan2(a.x) >= b.y.atan2(b.x) { [a, b] } else { [b, a] }
}

/// Whether both corners of the post at `post` are in the image and not hidden: the labels just inside
/// each (towards the `other` post, and inwards vertically) belong to the goal.
fn corners_visible(
    view: &RenderedView,
    post: &Point3<Robot>,
    other: &Point3<Robot>,
    height: f64,
    goal_id: u16,
) -> bool {
    let camera = &view.camera;
    let lift = Vector3::new(0.0, 0.0, height);
    let projections = [post, &(*post + lift), other, &(*other + lift)].map(|point| camera.project(point));
    let [Some(bottom), Some(top), Some(other_bottom), _] = projections else { return false };
    let towards_other = (other_bottom - bottom).try_normalize(1e-9).unwrap_or_default();
    let down = (bottom - top).try_normalize(1e-9).unwrap_or_default();
    let (width, height_px) = (f64::from(view.labels.width), f64::from(view.labels.height));
    let labelled_goal = |point: Point2<Image>| {
        let inside = point.x >= 0.0 && point.y >= 0.0 && point.x < width && point.y < height_px;
        inside && view.labels.object_at(point.x as u32, point.y as u32) == goal_id
    };
    let in_image =
        |point: &Point2<Image>| point.x >= 1.0 && point.y >= 1.0 && point.x < width - 1.0 && point.y < height_px - 1.0;
    let inset = CORNER_INSET;
    in_image(&top)
        && in_image(&bottom)
        && labelled_goal(top + (towards_other + down) * inset)
        && labelled_goal(bottom + (towards_other - down) * inset)
}
