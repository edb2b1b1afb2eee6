//! Speed of one 176x144 frame with camera effects on: a view down the field with the ball, a goal,
//! markers and four robots in it. Budget: 250 us per frame on one core. Measured twice: as wall time,
//! and as the thread's CPU time, which other processes on the shared cores do not inflate.

#[macro_use]
mod thread_cpu_time;

use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::render::{RenderParameters, Renderer, RobotPlacement, Scene, Team, Viewer};
use criterion::Criterion;
use criterion::measurement::Measurement;
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

fn busy_scene() -> Scene {
    let geometry = HeadGeometry::default();
    let posture = BodyPosture::default();
    let head = HeadAngles::new(-0.1, 0.1, 0.0, &geometry).unwrap();
    let viewer = Viewer { robot_to_field: Isometry2::new(-0.5, 0.2, 0.0), posture, head };
    let robots = [
        (Team::Red, 0.6, 0.3, 2.8),
        (Team::Red, 1.4, -0.5, 2.0),
        (Team::Blue, 1.0, 0.0, 0.3),
        (Team::Blue, 1.9, 0.1, 3.1),
    ]
    .map(|(team, x, y, theta)| RobotPlacement { team, robot_to_field: Isometry2::new(x, y, theta) })
    .to_vec();
    Scene::new(Field::default(), geometry, viewer, Some(Point2::new(0.3, 0.1)), robots).unwrap()
}

fn render_one_frame<M: Measurement + 'static>(criterion: &mut Criterion<M>, clock: &str) {
    let scene = busy_scene();
    let mut renderer = Renderer::new(RenderParameters::default());
    let mut rng = Pcg64Mcg::seed_from_u64(0);
    criterion.bench_function(&format!("render 176x144 frame, effects on, 4 robots ({clock})"), |bencher| {
        bencher.iter(|| renderer.render(&scene, &mut rng));
    });
}

main_on_both_clocks!(render_one_frame);
