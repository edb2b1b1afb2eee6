//! Modelled perception: what the vision would report, drawn from the truth with the fitted noise,
//! without rendering: each marker and goal edge fully in view (the observation model's noise), and
//! the ball and each other robot in view (the perception noise's), each reported at its kind's
//! detection rate with its range and bearing off by Gaussian noise. Robots' bodies hide what is
//! behind them.

use cmpack_aibo::CameraModel;
use cmpack_field::{Field, GoalEnd, LandmarkKind};
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::normalize_angle;
use cmpack_geometry::{Isometry2, Point2, Point3};
use cmpack_localization::{DistanceDeviation, LandmarkMap, ObservationModel};
use cmpack_vision::objects::{GoalCorners, GoalPercept, MarkerPercept, Percepts, RobotPercept, VisualObject};
use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

use crate::perception::{
    BodyShape, LandmarkInView, PerceptionNoise, RobotBodies, RobotInView, Sight, ball_in_view, landmarks_in_view,
    robots_in_view,
};
use crate::render::{RobotAppearance, RobotPlacement, Scene};

/// How far inside the image border a landmark, the ball's centre or a robot's uniform must be to
/// count as in view, pixels.
pub const IN_VIEW_MARGIN: f64 = 1.0;

/// Percepts drawn from the truth.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelledPerception {
    field: Field,
    map: LandmarkMap,
    landmarks: ObservationModel,
    objects: PerceptionNoise,
    appearance: RobotAppearance,
    body: BodyShape,
}

/// Whether an object in view at `range` and `bearing` is reported, as `detection_rate` says, and if
/// so the range and bearing measured, off by Gaussian errors of the deviations at that range.
fn draw<R: Rng + ?Sized>(
    detection_rate: f64,
    range_deviation: &DistanceDeviation,
    bearing_deviation: &DistanceDeviation,
    (range, bearing): (f64, f64),
    rng: &mut R,
) -> Option<(f64, f64)> {
    if !rng.random_bool(detection_rate) {
        return None;
    }
    let range_error: f64 = rng.sample(StandardNormal);
    let bearing_error: f64 = rng.sample(StandardNormal);
    let measured_range = (range + range_deviation.at(range) * range_error).max(0.0);
    Some((measured_range, normalize_angle(bearing + bearing_deviation.at(range) * bearing_error)))
}

/// Half the angle a thing `half_width` wide subtends at `range` (a right angle when nearer than that).
fn half_angle(half_width: f64, range: f64) -> f64 {
    (half_width / range.max(half_width)).asin()
}

/// The point at `range` and `bearing` from the robot-frame origin, at `height`.
fn at(range: f64, bearing: f64, height: f64) -> Point3<Robot> {
    Point3::new(range * bearing.cos(), range * bearing.sin(), height)
}

impl ModelledPerception {
    /// Modelled perception on `field`: the landmarks with the noise of `landmarks`, the ball and
    /// the robots (drawn as `appearance`, which is also how they hide things) with that of `objects`.
    pub fn new(
        field: &Field,
        landmarks: ObservationModel,
        objects: PerceptionNoise,
        appearance: &RobotAppearance,
    ) -> Self {
        Self {
            field: field.clone(),
            map: LandmarkMap::from_field(field),
            landmarks,
            objects,
            appearance: *appearance,
            body: BodyShape::new(appearance),
        }
    }

    /// What the viewer of `scene` (on this perception's field) reports seeing: each landmark fully
    /// in view, the ball and each robot in view within its kind's range, each as often as its
    /// kind's detection rate says, where its noise puts it.
    pub fn perceive<R: Rng + ?Sized>(&self, scene: &Scene, rng: &mut R) -> Percepts {
        let camera = scene.camera();
        let robot_to_field = scene.viewer().robot_to_field;
        let robots: Vec<Isometry2<Robot, FieldFrame>> =
            scene.robots().iter().map(|robot| robot.robot_to_field).collect();
        let sight = Sight::new(&camera, robot_to_field, IN_VIEW_MARGIN, RobotBodies::new(&self.body, &robots));
        let mut percepts = Percepts::default();
        for in_view in landmarks_in_view(&self.field, &self.map, &sight) {
            let noise = self.landmarks.noise(in_view.kind);
            let truth = (in_view.range, in_view.bearing);
            if let Some((range, bearing)) = draw(noise.detection_rate, &noise.range, &noise.bearing, truth, rng) {
                self.report(&mut percepts, &in_view, range, bearing, &camera, &robot_to_field);
            }
        }
        percepts.ball = scene.ball_in_field().and_then(|ball| self.ball_seen(ball, &sight, rng));
        percepts.robots = self.robots_seen(scene.robots(), &sight, rng);
        percepts
    }

    /// The ball lying at `ball` as the vision reports it, if it does.
    fn ball_seen<R: Rng + ?Sized>(&self, ball: Point2<FieldFrame>, sight: &Sight, rng: &mut R) -> Option<VisualObject> {
        let radius = self.field.ball.radius();
        let noise = &self.objects.ball;
        let in_view = ball_in_view(ball, radius, sight).filter(|in_view| in_view.range <= noise.max_range)?;
        let (range, bearing) =
            draw(noise.detection_rate, &noise.range, &noise.bearing, (in_view.range, in_view.bearing), rng)?;
        let half = half_angle(radius, range);
        Some(VisualObject::new(at(range, bearing, radius), bearing + half, bearing - half, 1.0, vec![]))
    }

    /// The robots `placements` (the bodies of `sight`) as the vision reports them, nearest first.
    fn robots_seen<R: Rng + ?Sized>(
        &self,
        placements: &[RobotPlacement],
        sight: &Sight,
        rng: &mut R,
    ) -> Vec<RobotPercept> {
        let noise = &self.objects.robot;
        let half_length = self.appearance.body_size[0] / 2.0;
        let mut in_view: Vec<RobotInView> = robots_in_view(&self.appearance, sight)
            .into_iter()
            .filter(|in_view| in_view.place.range <= noise.max_range)
            .collect();
        in_view.sort_by(|a, b| a.place.range.total_cmp(&b.place.range));
        in_view
            .into_iter()
            .filter_map(|in_view| {
                let truth = (in_view.place.range, in_view.place.bearing);
                let (range, bearing) = draw(noise.detection_rate, &noise.range, &noise.bearing, truth, rng)?;
                let half = half_angle(half_length, range);
                Some(RobotPercept {
                    team: placements[in_view.robot].team.field_color(),
                    object: VisualObject::new(at(range, bearing, 0.0), bearing + half, bearing - half, 1.0, vec![]),
                })
            })
            .collect()
    }

    /// Puts one landmark, seen at `range` and `bearing`, into `percepts` as the vision would.
    fn report(
        &self,
        percepts: &mut Percepts,
        in_view: &LandmarkInView,
        range: f64,
        bearing: f64,
        camera: &CameraModel,
        robot_to_field: &Isometry2<Robot, FieldFrame>,
    ) {
        let Some(landmark) = self.map.get(in_view.landmark) else { return };
        let at_height = |height: f64| at(range, bearing, height);
        match in_view.kind {
            LandmarkKind::Marker => {
                let Some(index) = self.field.markers.iter().position(|marker| marker.name == landmark.name) else {
                    return;
                };
                let marker = &self.field.markers[index];
                let meet = self.field.marker_shape.top_height - self.field.marker_shape.band_height;
                let half_width = half_angle(self.field.marker_shape.radius, range);
                percepts.markers.push(MarkerPercept {
                    top: marker.top,
                    bottom: marker.bottom,
                    marker_index: Some(index),
                    object: VisualObject::new(at_height(meet), bearing + half_width, bearing - half_width, 1.0, vec![]),
                    cut_at_top_or_bottom: false,
                    cut_at_side: false,
                });
            }
            LandmarkKind::GoalLeftEdge | LandmarkKind::GoalRightEdge => {
                let end = if landmark.position.x > 0.0 { GoalEnd::Attacked } else { GoalEnd::Defended };
                let colour = self.field.goal_colour(end);
                let index = match percepts.goals.iter().position(|goal| goal.color == colour) {
                    Some(index) => index,
                    None => {
                        percepts.goals.push(self.goal_seen(end, camera, robot_to_field));
                        percepts.goals.len() - 1
                    }
                };
                let edge = Some(VisualObject::new(at_height(0.0), bearing, bearing, 1.0, vec![]));
                let goal = &mut percepts.goals[index];
                if in_view.kind == LandmarkKind::GoalLeftEdge {
                    goal.left_edge = edge;
                } else {
                    goal.right_edge = edge;
                }
            }
        }
    }

    /// A goal seen with no edge yet, its corners where the true posts project.
    fn goal_seen(
        &self,
        end: GoalEnd,
        camera: &CameraModel,
        robot_to_field: &Isometry2<Robot, FieldFrame>,
    ) -> GoalPercept {
        let x = end.x_sign() * self.field.half_length();
        let left_y = end.x_sign() * self.field.goals.width / 2.0;
        let corner = |y: f64, height: f64| {
            let in_robot = robot_to_field.inverse_transform(Point2::new(x, y)).with_z(height);
            camera.project(&in_robot).unwrap_or_default()
        };
        let top = self.field.goals.height;
        let corners = [corner(left_y, top), corner(-left_y, top), corner(left_y, 0.0), corner(-left_y, 0.0)];
        GoalPercept {
            color: self.field.goal_colour(end),
            center: None,
            left_edge: None,
            right_edge: None,
            corners: GoalCorners { a: corners[0], b: corners[2], c: corners[0], d: corners[1], corners },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{Team, Viewer};
    use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
    use cmpack_geometry::angle_difference;
    use rand::SeedableRng;
    use rand_pcg::Pcg64Mcg;

    /// The viewer at the centre spot facing the attacked goal, head at `tilt` and `pan`.
    fn scene(tilt: f64, pan: f64, ball: Option<Point2<FieldFrame>>, robots: Vec<RobotPlacement>) -> Scene {
        let (field, head) = (Field::default(), HeadGeometry::default());
        let viewer = Viewer {
            robot_to_field: Isometry2::identity(),
            posture: BodyPosture::default(),
            head: HeadAngles::new(tilt, pan, 0.0, &head).unwrap(),
        };
        Scene::new(field, head, viewer, ball, robots).unwrap()
    }

    fn perception(objects: PerceptionNoise) -> ModelledPerception {
        ModelledPerception::new(&Field::default(), ObservationModel::default(), objects, &RobotAppearance::default())
    }

    fn red_at(x: f64, y: f64) -> RobotPlacement {
        RobotPlacement { team: Team::Red, robot_to_field: Isometry2::new(x, y, 1.2) }
    }

    /// Within this many binomial deviations of its expected count, a count of reports agrees with
    /// the configured rate: with a fixed seed the test is repeatable, and 4 deviations leave a
    /// correct model failing with a chance of 6e-5 under another seed.
    const RATE_TOLERANCE_DEVIATIONS: f64 = 4.0;

    fn agrees_with_rate(reports: usize, trials: usize, rate: f64) -> bool {
        let expected = trials as f64 * rate;
        let deviation = (trials as f64 * rate * (1.0 - rate)).sqrt();
        (reports as f64 - expected).abs() <= RATE_TOLERANCE_DEVIATIONS * deviation
    }

    #[test]
    fn landmarks_in_view_are_reported_near_where_they_are_at_the_model_s_rate() {
        let field = Field::default();
        let perception = perception(PerceptionNoise::default());
        let view = scene(0.05, 0.9, None, vec![]);
        let mut rng = Pcg64Mcg::seed_from_u64(2);
        let mut reports = 0;
        let trials = 400;
        for _ in 0..trials {
            let percepts = perception.perceive(&view, &mut rng);
            assert!(percepts.goals.is_empty(), "the goals are not in view");
            for marker in &percepts.markers {
                let truth = &field.markers[marker.marker_index.unwrap()];
                assert!(truth.name == "attacked-left" || truth.name == "halfway-left", "{}", truth.name);
                assert!(angle_difference(marker.object.bearing, truth.y.atan2(truth.x)).abs() < 0.05);
                assert!((marker.object.distance - truth.x.hypot(truth.y)).abs() < 0.2);
                reports += 1;
            }
        }
        let shape = BodyShape::new(&RobotAppearance::default());
        let camera = view.camera();
        let sight = Sight::new(&camera, Isometry2::identity(), IN_VIEW_MARGIN, RobotBodies::new(&shape, &[]));
        let in_view = landmarks_in_view(&field, &LandmarkMap::from_field(&field), &sight).len();
        assert!(in_view > 0);
        let rate = ObservationModel::default().marker.detection_rate;
        assert!(
            agrees_with_rate(reports, trials * in_view, rate),
            "{reports} reports of {} at {rate}",
            trials * in_view
        );
    }

    #[test]
    fn a_robot_straight_between_the_camera_and_the_ball_hides_it_and_one_beside_it_does_not() {
        let perception = perception(PerceptionNoise::default());
        let ball = Some(Point2::new(1.0, 0.0));
        let mut rng = Pcg64Mcg::seed_from_u64(5);
        let between = scene(-0.3, 0.0, ball, vec![red_at(0.5, 0.0)]);
        let beside = scene(-0.3, 0.0, ball, vec![red_at(0.5, 0.4)]);
        let trials = 200;
        let seen = |view: &Scene, rng: &mut Pcg64Mcg| {
            (0..trials).filter(|_| perception.perceive(view, rng).ball.is_some()).count()
        };
        assert_eq!(seen(&between, &mut rng), 0);
        let rate = PerceptionNoise::default().ball.detection_rate;
        let beside_reports = seen(&beside, &mut rng);
        assert!(agrees_with_rate(beside_reports, trials, rate), "{beside_reports} of {trials} at {rate}");
    }

    #[test]
    fn only_what_is_in_the_field_of_view_and_within_range_is_reported() {
        let mut noise = PerceptionNoise::default();
        noise.ball.max_range = 1.2;
        let perception = perception(noise);
        let mut rng = Pcg64Mcg::seed_from_u64(6);
        let out_of_sight = [
            scene(-0.3, 0.0, Some(Point2::new(-0.5, 0.0)), vec![]),
            scene(-0.3, 0.0, Some(Point2::new(0.5, 0.6)), vec![]),
            scene(-0.3, 1.5, Some(Point2::new(1.0, 0.0)), vec![]),
            scene(-0.1, 0.0, Some(Point2::new(1.5, 0.0)), vec![]),
        ];
        for view in &out_of_sight {
            assert!((0..100).all(|_| perception.perceive(view, &mut rng).ball.is_none()), "{:?}", view.ball_in_field());
        }
        let in_range = scene(-0.1, 0.0, Some(Point2::new(1.1, 0.0)), vec![]);
        assert!((0..100).any(|_| perception.perceive(&in_range, &mut rng).ball.is_some()));
        let robots = vec![red_at(-0.6, 0.0), red_at(1.0, 0.05)];
        let view = scene(-0.1, 0.0, None, robots);
        for _ in 0..100 {
            let robots = perception.perceive(&view, &mut rng).robots;
            assert!(robots.len() <= 1 && robots.iter().all(|robot| robot.object.bearing.abs() < 0.5), "{robots:?}");
        }
    }

    #[test]
    fn the_ball_and_robots_are_reported_at_the_configured_rates_with_the_configured_spread() {
        let mut noise = PerceptionNoise::default();
        noise.ball.detection_rate = 0.7;
        noise.robot.detection_rate = 0.6;
        let perception = perception(noise);
        let robot = RobotPlacement { team: Team::Blue, robot_to_field: Isometry2::new(1.5, -0.2, 2.0) };
        let view = scene(-0.2, 0.0, Some(Point2::new(1.0, 0.2)), vec![robot]);
        let mut rng = Pcg64Mcg::seed_from_u64(7);
        let trials = 4000;
        let (mut ball_ranges, mut robot_bearings) = (Vec::new(), Vec::new());
        for _ in 0..trials {
            let percepts = perception.perceive(&view, &mut rng);
            ball_ranges.extend(percepts.ball.map(|ball| ball.distance - 1.0f64.hypot(0.2)));
            for seen in &percepts.robots {
                assert_eq!(seen.team, cmpack_field::FieldColor::Blue);
                robot_bearings.push(angle_difference(seen.object.bearing, (-0.2f64).atan2(1.5)));
            }
        }
        assert!(agrees_with_rate(ball_ranges.len(), trials, 0.7), "{} balls of {trials}", ball_ranges.len());
        assert!(agrees_with_rate(robot_bearings.len(), trials, 0.6), "{} robots of {trials}", robot_bearings.len());
        let spread =
            |errors: &[f64]| (errors.iter().map(|error| error * error).sum::<f64>() / errors.len() as f64).sqrt();
        let ball_deviation = noise.ball.range.at(1.0f64.hypot(0.2));
        let robot_deviation = noise.robot.bearing.at(1.5f64.hypot(0.2));
        // Some 2500 draws each: a sample deviation is within 3% of the true one but for one time in a
        // thousand; 10% leaves room for the range's cut at zero.
        assert!(
            (spread(&ball_ranges) / ball_deviation - 1.0).abs() < 0.1,
            "{} against {ball_deviation}",
            spread(&ball_ranges)
        );
        assert!(
            (spread(&robot_bearings) / robot_deviation - 1.0).abs() < 0.1,
            "{} against {robot_deviation}",
            spread(&robot_bearings)
        );
    }
}
