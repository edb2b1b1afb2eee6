//! A point projected by the camera model lands on the pixel where the renderer draws it.

mod common;

use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2, Point3};
use cmpack_sim::render::{CameraEffects, ObjectKind, shapes::Ground};

type ImagePoint = cmpack_geometry::Point2<cmpack_geometry::frames::Image>;

#[test]
fn the_ball_centre_projects_onto_a_ball_pixel_from_many_viewpoints() {
    let radius = Field::default().ball.radius();
    for (pose, head, aim) in [
        (Isometry2::new(0.0, 0.0, 0.0), [0.0, 0.0, 0.0], ImagePoint::new(88.3, 110.6)),
        (Isometry2::new(-1.0, 0.5, -0.4), [-0.5, 0.3, 0.2], ImagePoint::new(30.2, 70.9)),
        (Isometry2::new(1.5, -0.8, 2.0), [-1.2, -0.2, -0.4], ImagePoint::new(150.6, 20.1)),
        (Isometry2::new(0.3, 1.2, -1.0), [-0.3, -0.6, 0.0], ImagePoint::new(5.5, 130.4)),
    ] {
        // Put the ball where the ray through `aim` meets the plane of ball centres.
        let camera = common::scene(Field::default(), pose, head, None, vec![]).camera();
        let centre_in_robot = camera.point_on_plane(&aim, radius).unwrap();
        let centre = pose.transform(Point2::new(centre_in_robot.x, centre_in_robot.y));
        let scene = common::scene(Field::default(), pose, head, Some(centre), vec![]);
        let view = common::render(&scene, CameraEffects::default(), 1);
        let ball_id = view.objects.iter().find(|object| object.kind == ObjectKind::Ball).unwrap().id;
        let (x, y) = common::pixel_of(&scene, &view, Point3::new(centre.x, centre.y, radius)).expect("ball in view");
        assert_eq!((x, y), (aim.x.floor() as u32, aim.y.floor() as u32));
        assert_eq!(view.labels.object_at(x, y), ball_id, "pose {pose:?}");
    }
}

#[test]
fn ground_points_seen_through_the_camera_model_carry_the_surface_the_renderer_drew() {
    let field = Field::default();
    let ground = Ground::new(&field);
    let scene = common::scene(field, Isometry2::new(-0.4, 0.1, 0.3), [-0.7, 0.2, 0.1], None, vec![]);
    let view = common::render(&scene, CameraEffects::clean(), 0);
    let mut ground_pixels = 0;
    for y in (0..144).step_by(3) {
        for x in (0..176).step_by(3) {
            let centre = ImagePoint::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
            let Some(point_in_robot) = view.camera.point_on_plane(&centre, 0.0) else { continue };
            let point_in_field =
                scene.viewer().robot_to_field.transform(Point2::new(point_in_robot.x, point_in_robot.y));
            let (_, expected_object) = ground.surface_at(point_in_field.x, point_in_field.y);
            assert_eq!(view.labels.object_at(x, y), expected_object, "pixel ({x}, {y}) at {point_in_field}");
            ground_pixels += 1;
        }
    }
    assert!(ground_pixels > 2000, "{ground_pixels}");
}
