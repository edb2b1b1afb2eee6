//! Speed of one modelled perception call on a busy field: the viewer looking down the field with the
//! ball, markers, a goal and seven other robots about (four of them in front, some hiding others).
//! Measured as wall time and as the thread's CPU time, which other processes on the shared cores do
//! not inflate. The budget is the whole match's: a 2 x 10 min four-a-side modelled match in 3 s on
//! two cores makes 240 000 of these calls beside the robots' software, motion and physics.

#[macro_use]
mod thread_cpu_time;

use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2};
use cmpack_localization::ObservationModel;
use cmpack_sim::perception::{ModelledPerception, PerceptionNoise};
use cmpack_sim::render::{RenderParameters, RobotPlacement, Scene, Team, Viewer};
use criterion::Criterion;
use criterion::measurement::Measurement;
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

fn busy_scene() -> Scene {
    let geometry = HeadGeometry::default();
    let posture = BodyPosture::default();
    let head = HeadAngles::new(-0.2, 0.1, 0.0, &geometry).unwrap();
    let viewer = Viewer { robot_to_field: Isometry2::new(-0.5, 0.2, 0.0), posture, head };
    let robots = [
        (Team::Red, 0.6, 0.3, 2.8),
        (Team::Red, 1.4, -0.5, 2.0),
        (Team::Red, -1.8, 0.0, 0.0),
        (Team::Blue, 1.0, 0.0, 0.3),
        (Team::Blue, 1.9, 0.1, 3.1),
        (Team::Blue, -1.0, -1.0, 1.0),
        (Team::Blue, 2.0, 0.0, 3.1),
    ]
    .map(|(team, x, y, theta)| RobotPlacement { team, robot_to_field: Isometry2::new(x, y, theta) })
    .to_vec();
    Scene::new(Field::default(), geometry, viewer, Some(Point2::new(0.3, 0.1)), robots).unwrap()
}

fn perceive_once<M: Measurement + 'static>(criterion: &mut Criterion<M>, clock: &str) {
    let scene = busy_scene();
    let perception = ModelledPerception::new(
        scene.field(),
        ObservationModel::default(),
        PerceptionNoise::default(),
        &RenderParameters::default().robot_appearance,
    );
    let mut rng = Pcg64Mcg::seed_from_u64(0);
    criterion.bench_function(&format!("modelled perception, ball and 7 robots ({clock})"), |bencher| {
        bencher.iter(|| perception.perceive(&scene, &mut rng));
    });
}

main_on_both_clocks!(perceive_once);
