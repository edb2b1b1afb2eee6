//! Random, plausible game views (for evaluating and training the vision): the viewer anywhere on the field facing
//! anywhere, its head tilted, panned and a little rolled within its limits, the ball usually placed
//! somewhere in view (often near the image edge, sometimes out of view or absent), and up to four
//! other robots of either team standing about, in front of things or not.

use crate::render::{RobotPlacement, Scene, Team, Viewer};
use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2, frames};
use rand::{Rng, RngExt};

/// Keeps every placed thing this far inside the field's outline, metres.
const FIELD_MARGIN: f64 = 0.15;
/// Robots stand at least this far from the viewer and from each other, metres.
const ROBOT_SPACING: f64 = 0.3;
/// Balls placed in view lie at most this far away, metres.
const FARTHEST_BALL_IN_VIEW: f64 = 3.0;

fn point_on_field<R: Rng + ?Sized>(field: &Field, rng: &mut R) -> Point2<frames::Field> {
    loop {
        let x = rng.random_range(-field.half_length()..field.half_length());
        let y = rng.random_range(-field.half_width()..field.half_width());
        let inner = |dx: f64, dy: f64| field.contains(x + dx, y + dy);
        if inner(FIELD_MARGIN, FIELD_MARGIN)
            && inner(-FIELD_MARGIN, -FIELD_MARGIN)
            && inner(FIELD_MARGIN, -FIELD_MARGIN)
            && inner(-FIELD_MARGIN, FIELD_MARGIN)
        {
            return Point2::new(x, y);
        }
    }
}

fn head_angles<R: Rng + ?Sized>(geometry: &HeadGeometry, rng: &mut R) -> HeadAngles {
    let tilt = rng.random_range((-50f64).to_radians()..15f64.to_radians());
    let pan = rng.random_range((-80f64).to_radians()..80f64.to_radians());
    let roll = rng.random_range((-8f64).to_radians()..8f64.to_radians());
    HeadAngles::new(tilt, pan, roll, geometry).unwrap_or_else(|_| HeadAngles::new(0.0, 0.0, 0.0, geometry).unwrap())
}

/// A ball somewhere the camera of `viewer` sees (any pixel, the edges included), if one falls on the field.
fn ball_in_view<R: Rng + ?Sized>(
    field: &Field,
    geometry: &HeadGeometry,
    viewer: &Viewer,
    rng: &mut R,
) -> Option<Point2<frames::Field>> {
    let camera = cmpack_aibo::CameraModel::new(geometry, &viewer.posture, &viewer.head);
    let (width, height) = (f64::from(camera.intrinsics.width), f64::from(camera.intrinsics.height));
    let pixel = Point2::new(rng.random_range(-4.0..width + 4.0), rng.random_range(-4.0..height + 4.0));
    let in_robot = camera.point_on_plane(&pixel, field.ball.radius())?;
    if in_robot.x.hypot(in_robot.y) > FARTHEST_BALL_IN_VIEW {
        return None;
    }
    let in_field = viewer.robot_to_field.transform(in_robot.xy());
    field.contains(in_field.x, in_field.y).then_some(in_field)
}

/// One random scene on `field`.
pub fn random_scene<R: Rng + ?Sized>(field: &Field, rng: &mut R) -> Scene {
    let geometry = HeadGeometry::default();
    loop {
        let at = point_on_field(field, rng);
        let heading = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        let viewer = Viewer {
            robot_to_field: Isometry2::from_origin_and_heading(at, heading),
            posture: BodyPosture::default(),
            head: head_angles(&geometry, rng),
        };
        let ball = match rng.random_range(0..10) {
            0 | 1 => None,
            2 | 3 => Some(point_on_field(field, rng)),
            _ => ball_in_view(field, &geometry, &viewer, rng).or_else(|| Some(point_on_field(field, rng))),
        };
        let mut robots: Vec<RobotPlacement> = Vec::new();
        for _ in 0..rng.random_range(0..=4) {
            let spot = point_on_field(field, rng);
            let crowded = (spot - at).norm() < ROBOT_SPACING
                || ball.is_some_and(|ball| (spot - ball).norm() < ROBOT_SPACING / 2.0)
                || robots.iter().any(|robot| (spot - robot.robot_to_field.origin()).norm() < ROBOT_SPACING);
            if !crowded {
                let team = if rng.random_bool(0.5) { Team::Red } else { Team::Blue };
                let theta = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
                robots.push(RobotPlacement { team, robot_to_field: Isometry2::from_origin_and_heading(spot, theta) });
            }
        }
        if let Ok(scene) = Scene::new(field.clone(), geometry.clone(), viewer, ball, robots) {
            return scene;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_pcg::Pcg64Mcg;

    #[test]
    fn scenes_are_on_the_field_and_the_same_seed_gives_the_same_scene() {
        let field = Field::default();
        let mut rng = Pcg64Mcg::seed_from_u64(9);
        let scenes: Vec<Scene> = (0..50).map(|_| random_scene(&field, &mut rng)).collect();
        assert!(scenes.iter().filter(|scene| scene.ball_in_field().is_some()).count() > 25);
        assert!(scenes.iter().any(|scene| !scene.robots().is_empty()));
        assert_eq!(
            random_scene(&field, &mut Pcg64Mcg::seed_from_u64(3)),
            random_scene(&field, &mut Pcg64Mcg::seed_from_u64(3))
        );
    }
}
