//! The label image and the truth agree with the picture: in a clean frame every pixel has its label's
//! palette colour; the truth's boxes, counts and classes are those of the labels; the truth's
//! positions are where things are; noise changes the picture but not the labels, and only with the seed.

mod common;

use cmpack_field::{Field, FieldColor};
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::render::{CameraEffects, Palette, RobotPlacement, Scene, Surface, Team, ViewTruth};

fn busy_scene() -> Scene {
    let robots = vec![
        RobotPlacement { team: Team::Red, robot_to_field: Isometry2::new(1.2, 0.4, 2.5) },
        RobotPlacement { team: Team::Blue, robot_to_field: Isometry2::new(1.6, -0.3, 1.0) },
    ];
    common::scene(
        Field::default(),
        Isometry2::new(0.2, 0.1, 0.05),
        [-0.15, 0.0, 0.0],
        Some(Point2::new(0.7, 0.05)),
        robots,
    )
}

#[test]
fn clean_pixels_have_the_palette_colour_of_their_label_class() {
    let view = common::render(&busy_scene(), CameraEffects::clean(), 0);
    let palette = Palette::default();
    let mut classes_seen = [false; 9];
    for y in 0..144 {
        for x in 0..176 {
            let class = view.labels.class_at(x, y);
            let pixel = view.frame.pixel(x, y);
            let matches = Surface::ALL
                .iter()
                .filter(|surface| surface.class().index() == class)
                .any(|surface| palette.yuv(*surface).map(|channel| channel.round() as u8) == pixel);
            assert!(matches, "pixel ({x}, {y}) {pixel:?} is not a colour of class {class}");
            let object = view.objects.get(view.labels.object_at(x, y)).unwrap();
            assert_eq!(object.class.index(), class, "pixel ({x}, {y}) of {}", object.name);
            classes_seen[usize::from(class)] = true;
        }
    }
    for class in [
        FieldColor::Orange,
        FieldColor::Yellow,
        FieldColor::Green,
        FieldColor::White,
        FieldColor::Red,
        FieldColor::Blue,
    ] {
        assert!(classes_seen[usize::from(class.index())], "{class:?} not in view");
    }
}

#[test]
fn the_truth_boxes_and_counts_are_those_of_the_labels_and_positions_are_true() {
    let scene = busy_scene();
    let view = common::render(&scene, CameraEffects::default(), 3);
    let truth = ViewTruth::new(&view, &scene);
    let mut total = 0;
    for object in &truth.objects {
        let [x0, y0, x1, y1] = object.pixel_box;
        let mut count = 0;
        for y in 0..144 {
            for x in 0..176 {
                if view.labels.object_at(x, y) == object.id {
                    assert!((x0..=x1).contains(&x) && (y0..=y1).contains(&y), "{} at ({x}, {y})", object.name);
                    count += 1;
                }
            }
        }
        assert_eq!(count, object.pixel_count, "{}", object.name);
        for (x, y) in [(x0, y0), (x1, y1)] {
            let on_edge_row = (x0..=x1).any(|column| view.labels.object_at(column, y) == object.id);
            let on_edge_column = (y0..=y1).any(|row| view.labels.object_at(x, row) == object.id);
            assert!(on_edge_row && on_edge_column, "{} box is not tight", object.name);
        }
        total += count;
    }
    assert_eq!(total, 176 * 144);
    let ball = truth.object("ball").unwrap();
    let [x, y, z] = ball.position_in_robot.unwrap();
    let expected = scene.viewer().robot_to_field.inverse().transform(Point2::new(0.7, 0.05));
    assert!((x - expected.x).abs() < 1e-12 && (y - expected.y).abs() < 1e-12 && (z - 0.0425).abs() < 1e-12);
    assert_eq!(ball.class, FieldColor::Orange);
    let camera = &truth.camera;
    let lens = view.camera_to_field.origin();
    assert_eq!(camera.camera_in_field.position, [lens.x, lens.y, lens.z]);
    assert_eq!(camera.intrinsics, view.camera.intrinsics);
}

#[test]
fn noise_changes_pixels_not_labels_and_the_seed_makes_it_repeatable() {
    let scene = busy_scene();
    let clean = common::render(&scene, CameraEffects::clean(), 0);
    let first = common::render(&scene, CameraEffects::default(), 11);
    let again = common::render(&scene, CameraEffects::default(), 11);
    let other = common::render(&scene, CameraEffects::default(), 12);
    assert_eq!(first.labels, clean.labels);
    assert_eq!(first.frame, again.frame);
    assert_ne!(first.frame, other.frame);
    assert_ne!(first.frame, clean.frame);
}

#[test]
fn vignetting_darkens_the_corners_of_a_uniform_view() {
    // Looking straight down at the carpet from the centre of a half: carpet in every pixel.
    let mut effects = CameraEffects::clean();
    effects.vignetting = CameraEffects::default().vignetting;
    let scene = common::scene(Field::default(), Isometry2::new(-1.0, 0.6, 0.0), [-1.4, 0.0, 0.0], None, vec![]);
    let view = common::render(&scene, effects, 0);
    let (centre, corner) = (view.frame.pixel(88, 72)[0], view.frame.pixel(0, 0)[0]);
    assert_eq!(view.labels.class_at(0, 0), FieldColor::Green.index());
    assert!(f32::from(corner) < 0.75 * f32::from(centre), "corner {corner}, centre {centre}");
}
