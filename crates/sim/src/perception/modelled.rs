//! Modelled perception: what the vision would report, drawn from the truth with the noise the
//! fitted observation model gives, without rendering: each marker and goal edge fully in view is
//! reported with the kind's detection rate, its range and bearing off by Gaussian noise.

use cmpack_aibo::CameraModel;
use cmpack_field::{Field, GoalEnd, LandmarkKind};
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2, Point3};
use cmpack_localization::{LandmarkMap, ObservationModel};
use cmpack_vision::objects::{GoalCorners, GoalPercept, MarkerPercept, Percepts, VisualObject};
use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

use crate::perception::in_view::{LandmarkInView, landmarks_in_view};

/// How far inside the image border a landmark must be to count as in view, pixels.
pub const IN_VIEW_MARGIN: f64 = 1.0;

/// Percepts drawn from the truth.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelledPerception {
    field: Field,
    map: LandmarkMap,
    model: ObservationModel,
}

impl ModelledPerception {
    /// Modelled perception of `field`'s landmarks with the noise of `model`.
    pub fn new(field: &Field, model: ObservationModel) -> Self {
        Self { field: field.clone(), map: LandmarkMap::from_field(field), model }
    }

    /// What a robot at `robot_to_field` whose camera is `camera` reports seeing.
    pub fn perceive<R: Rng + ?Sized>(
        &self,
        camera: &CameraModel,
        robot_to_field: &Isometry2<Robot, FieldFrame>,
        rng: &mut R,
    ) -> Percepts {
        let mut percepts = Percepts::default();
        for in_view in landmarks_in_view(&self.field, &self.map, camera, robot_to_field, IN_VIEW_MARGIN) {
            let noise = self.model.noise(in_view.kind);
            if !rng.random_bool(noise.detection_rate) {
                continue;
            }
            let range_error: f64 = rng.sample(StandardNormal);
            let bearing_error: f64 = rng.sample(StandardNormal);
            let range = (in_view.range + noise.range.at(in_view.range) * range_error).max(0.0);
            let bearing = in_view.bearing + noise.bearing.at(in_view.range) * bearing_error;
            self.report(&mut percepts, &in_view, range, bearing, camera, robot_to_field);
        }
        percepts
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
        let at_height = |height: f64| Point3::<Robot>::new(range * bearing.cos(), range * bearing.sin(), height);
        match in_view.kind {
            LandmarkKind::Marker => {
                let Some(index) = self.field.markers.iter().position(|marker| marker.name == landmark.name) else {
                    return;
                };
                let marker = &self.field.markers[index];
                let meet = self.field.marker_shape.top_height - self.field.marker_shape.band_height;
                let half_width = (self.field.marker_shape.radius / range.max(self.field.marker_shape.radius)).asin();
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
    use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
    use cmpack_geometry::angle_difference;
    use rand::SeedableRng;
    use rand_pcg::Pcg64Mcg;

    #[test]
    fn landmarks_in_view_are_reported_near_where_they_are_at_the_model_s_rate() {
        let (field, head) = (Field::default(), HeadGeometry::default());
        let model = ObservationModel::default();
        let perception = ModelledPerception::new(&field, model);
        let posture = BodyPosture::default();
        let camera = CameraModel::new(&head, &posture, &HeadAngles::new(0.05, 0.9, 0.0, &head).unwrap());
        let robot_to_field = Isometry2::new(0.0, 0.0, 0.0);
        let mut rng = Pcg64Mcg::seed_from_u64(2);
        let mut reports = 0;
        for _ in 0..400 {
            let percepts = perception.perceive(&camera, &robot_to_field, &mut rng);
            assert!(percepts.goals.is_empty(), "the goals are not in view");
            for marker in &percepts.markers {
                let name = &field.markers[marker.marker_index.unwrap()].name;
                assert!(name == "attacked-left" || name == "halfway-left", "{name}");
                let truth = field.markers[marker.marker_index.unwrap()].clone();
                let bearing = truth.y.atan2(truth.x);
                assert!(angle_difference(marker.object.bearing, bearing).abs() < 0.05);
                assert!((marker.object.distance - truth.x.hypot(truth.y)).abs() < 0.2);
                reports += 1;
            }
        }
        let in_view =
            landmarks_in_view(&field, &LandmarkMap::from_field(&field), &camera, &robot_to_field, IN_VIEW_MARGIN);
        assert!(!in_view.is_empty());
        let expected = 400.0 * in_view.len() as f64 * model.marker.detection_rate;
        assert!((f64::from(reports) - expected).abs() < 0.1 * expected, "{reports} reports, expected about {expected}");
    }
}
