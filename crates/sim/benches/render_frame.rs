//! Speed of one 176x144 frame with camera effects on: a view down the field with the ball, a goal,
//! markers and four robots in it, rendered with its labels (as `cmpack render` does) and into a
//! camera's image (as a match's cameras do); and a scrum, seven robots within a metre round the
//! ball, into a camera's image. Budget: 250 us per frame on one core. Measured twice: as wall
//! time, and as the thread's CPU time, which other processes on the shared cores do not inflate.

#[macro_use]
mod thread_cpu_time;

use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::render::{RenderParameters, Renderer, RobotPlacement, Scene, Team, Viewer};
use cmpack_vision::YuvImage;
use criterion::Criterion;
use criterion::measurement::Measurement;
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// A view from `(x, y, heading)` with the head at `(tilt, pan)`, of `robots` (team, x, y,
/// heading) and the ball at `ball`.
fn scene(viewer: (f64, f64, f64), head: (f64, f64), robots: &[(Team, f64, f64, f64)], ball: (f64, f64)) -> Scene {
    let geometry = HeadGeometry::default();
    let posture = BodyPosture::default();
    let head = HeadAngles::new(head.0, head.1, 0.0, &geometry).unwrap();
    let viewer = Viewer { robot_to_field: Isometry2::new(viewer.0, viewer.1, viewer.2), posture, head };
    let robots = robots
        .iter()
        .map(|&(team, x, y, theta)| RobotPlacement { team, robot_to_field: Isometry2::new(x, y, theta) })
        .collect();
    Scene::new(Field::default(), geometry, viewer, Some(Point2::new(ball.0, ball.1)), robots).unwrap()
}

fn busy_scene() -> Scene {
    let robots = [
        (Team::Red, 0.6, 0.3, 2.8),
        (Team::Red, 1.4, -0.5, 2.0),
        (Team::Blue, 1.0, 0.0, 0.3),
        (Team::Blue, 1.9, 0.1, 3.1),
    ];
    scene((-0.5, 0.2, 0.0), (-0.1, 0.1), &robots, (0.3, 0.1))
}

/// Seven robots within a metre of the ball in front of the viewer, the ball at its feet: the
/// frames a match spends most of its rendering on (`cmpack render --pose 0,0,0 --head -0.25,0,0
/// --ball 0.3,0 --robot red:0.5,0.12,2.9 ...` draws it).
fn scrum_scene() -> Scene {
    let robots = [
        (Team::Red, 0.5, 0.12, 2.9),
        (Team::Red, 0.75, -0.3, 2.5),
        (Team::Red, 0.9, 0.35, -2.4),
        (Team::Blue, 0.55, -0.15, 0.4),
        (Team::Blue, 1.0, 0.05, 2.9),
        (Team::Blue, 0.7, 0.3, -1.2),
        (Team::Blue, 1.3, -0.4, -2.0),
    ];
    scene((0.0, 0.0, 0.0), (-0.25, 0.0), &robots, (0.3, 0.0))
}

fn render_one_frame<M: Measurement + 'static>(criterion: &mut Criterion<M>, clock: &str) {
    let scene = busy_scene();
    let mut renderer = Renderer::new(RenderParameters::default());
    let mut rng = Pcg64Mcg::seed_from_u64(0);
    criterion.bench_function(&format!("render 176x144 frame, effects on, 4 robots ({clock})"), |bencher| {
        bencher.iter(|| renderer.render(&scene, &mut rng));
    });
    for (name, scene) in [("4 robots", scene), ("scrum of 7 robots", scrum_scene())] {
        let mut image = YuvImage::zeroed(176, 144).unwrap();
        criterion.bench_function(&format!("camera frame 176x144, effects on, {name} ({clock})"), |bencher| {
            bencher.iter(|| renderer.render_frame_into(&scene, &mut rng, &mut image).unwrap());
        });
    }
}

main_on_both_clocks!(render_one_frame);
