//! Every default landmark is drawn where the field says: each marker's bands at their heights on its
//! axis, each goal edge between goal-coloured pixels inside and something else outside.

mod common;

use cmpack_field::{Field, LandmarkKind};
use cmpack_geometry::frames::{self, Robot};
use cmpack_geometry::{Isometry2, Point2, Point3};
use cmpack_sim::render::{CameraEffects, ObjectKind};

fn facing(from: Point2<frames::Field>, target: Point2<frames::Field>) -> Isometry2<Robot, frames::Field> {
    let towards = target - from;
    Isometry2::new(from.x, from.y, towards.y.atan2(towards.x))
}

#[test]
fn every_marker_shows_its_bands_and_base_on_its_axis_in_the_field_colours() {
    let field = Field::default();
    for (index, marker) in field.markers.iter().enumerate() {
        let viewpoint = Point2::new(marker.x * 0.5, 0.0);
        let scene = common::scene(
            field.clone(),
            facing(viewpoint, Point2::new(marker.x, marker.y)),
            [0.0, 0.0, 0.0],
            None,
            vec![],
        );
        let view = common::render(&scene, CameraEffects::clean(), 0);
        let base_top = field.marker_shape.base_top_height();
        let band = field.marker_shape.band_height;
        // Points on the near face of the cylinder, towards the viewer.
        let towards_viewer =
            (viewpoint - Point2::new(marker.x, marker.y)).normalize() * field.marker_shape.radius * 0.9;
        let on_face = |height: f64| Point3::new(marker.x + towards_viewer.x, marker.y + towards_viewer.y, height);
        let expectations = [
            (on_face(base_top + 1.5 * band), ObjectKind::MarkerBand { marker: index, top: true }, marker.top),
            (on_face(base_top + 0.5 * band), ObjectKind::MarkerBand { marker: index, top: false }, marker.bottom),
            (on_face(0.15), ObjectKind::MarkerBase { marker: index }, cmpack_field::FieldColor::White),
        ];
        for (point, kind, class) in expectations {
            let seen =
                common::object_seen_at(&scene, &view, point).unwrap_or_else(|| panic!("{} out of view", marker.name));
            assert_eq!((&seen.kind, seen.class), (&kind, class), "marker {}", marker.name);
        }
    }
}

#[test]
fn every_goal_edge_separates_goal_pixels_inside_from_others_outside() {
    let field = Field::default();
    for landmark in field.landmarks().into_iter().filter(|landmark| landmark.kind != LandmarkKind::Marker) {
        let scene = common::scene(
            field.clone(),
            facing(Point2::origin(), Point2::new(landmark.x, landmark.y)),
            [0.0, 0.0, 0.0],
            None,
            vec![],
        );
        let view = common::render(&scene, CameraEffects::clean(), 0);
        let sign_x = landmark.x.signum();
        let inward_y = -landmark.y.signum() * 0.04;
        let height = field.goals.height * 0.6;
        let inside = Point3::new(landmark.x + sign_x * 0.02, landmark.y + inward_y, height);
        let outside = Point3::new(landmark.x, landmark.y - inward_y, height);
        let seen_inside = common::object_seen_at(&scene, &view, inside).unwrap();
        assert!(
            matches!(seen_inside.kind, ObjectKind::Goal { .. }),
            "{}: inside shows {}",
            landmark.name,
            seen_inside.name
        );
        let seen_outside = common::object_seen_at(&scene, &view, outside).unwrap();
        assert!(
            !matches!(seen_outside.kind, ObjectKind::Goal { .. }),
            "{}: outside shows {}",
            landmark.name,
            seen_outside.name
        );
        // A left edge is on the left of the goal in the image: the goal's centre projects to its right.
        let edge_u = common::image_of(&scene, &view, Point3::new(landmark.x, landmark.y, height)).unwrap().x;
        let centre_u = common::image_of(&scene, &view, Point3::new(landmark.x, 0.0, height)).unwrap().x;
        let centre_is_right_of_edge = centre_u > edge_u;
        assert_eq!(centre_is_right_of_edge, landmark.kind == LandmarkKind::GoalLeftEdge, "{}", landmark.name);
    }
}
