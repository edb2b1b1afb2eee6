//! The table derived from the palette classifies rendered pixels into their label classes: all of
//! them in clean frames, nearly all with noise, vignetting and shading on.

mod common;

use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::render::{CameraEffects, Palette, RobotPlacement, Team, rendered_threshold_table};

fn scenes() -> Vec<cmpack_sim::render::Scene> {
    let robots = vec![
        RobotPlacement { team: Team::Red, robot_to_field: Isometry2::new(0.9, 0.5, 2.5) },
        RobotPlacement { team: Team::Blue, robot_to_field: Isometry2::new(1.3, -0.3, 1.0) },
    ];
    vec![
        common::scene(
            Field::default(),
            Isometry2::new(-0.5, 0.0, 0.0),
            [0.0, 0.0, 0.0],
            Some(Point2::new(0.4, 0.1)),
            robots,
        ),
        common::scene(Field::default(), Isometry2::new(0.1, -0.3, 1.45), [0.1, 0.0, 0.0], None, vec![]),
        common::scene(Field::default(), Isometry2::new(-1.2, 0.4, 2.9), [0.05, 0.3, 0.0], None, vec![]),
        common::scene(
            Field::default(),
            Isometry2::new(1.0, -0.15, 0.17),
            [-0.3, 0.0, 0.0],
            Some(Point2::new(1.35, -0.1)),
            vec![],
        ),
    ]
}

fn wrong_fraction(effects: CameraEffects, table_effects: &CameraEffects) -> f64 {
    let table = rendered_threshold_table(&Palette::default(), table_effects);
    let (mut wrong, mut total) = (0usize, 0usize);
    for (seed, scene) in scenes().iter().enumerate() {
        let view = common::render(scene, effects, seed as u64);
        for (index, class) in view.labels.classes.iter().enumerate() {
            let classified = table.class_of(view.frame.y[index], view.frame.u[index], view.frame.v[index]);
            wrong += usize::from(classified != *class);
            total += 1;
        }
    }
    wrong as f64 / total as f64
}

#[test]
fn clean_frames_classify_exactly() {
    assert_eq!(wrong_fraction(CameraEffects::clean(), &CameraEffects::default()), 0.0);
}

#[test]
fn noisy_frames_classify_almost_everywhere() {
    let wrong = wrong_fraction(CameraEffects::default(), &CameraEffects::default());
    assert!(wrong < 0.002, "{:.4}% of pixels misclassified", wrong * 100.0);
}
