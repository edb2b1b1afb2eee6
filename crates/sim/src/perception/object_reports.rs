//! The samples the ball's and the robots' noise is fitted to: the random game views `cmpack eval
//! vision` scores (the ball often in view, up to four robots of either team about), rendered and
//! run through the whole vision. Each ball and robot the modelled perception would have in view is
//! a sighting: the ball is reported when the vision reports a ball, a robot when it reports one of
//! that robot's team near its bearing (nearest robots matched first); each report is compared with
//! where the thing truly is.

use cmpack_field::Field;
use cmpack_geometry::angle_difference;
use cmpack_vision::objects::{RobotPercept, VisualObject};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

use crate::perception::{
    BodyShape, IN_VIEW_MARGIN, KindSamples, ObjectInView, RenderedPerception, ReportError, RobotBodies, Sight,
    Sighting, ball_in_view, robots_in_view,
};
use crate::render::RenderParameters;
use crate::{SimError, random_scene};

/// A robot report this close in bearing to a robot in view, radians, is taken to be of it (the
/// bound `cmpack eval vision` matches robots with).
pub const ROBOT_MATCH_BEARING: f64 = 0.1745;

/// Adds one sighting of `truth` to `samples`, with the vision's `report` of it if there is one.
fn add_sighting(samples: &mut KindSamples, truth: &ObjectInView, report: Option<&VisualObject>) {
    samples.sightings.push(Sighting { distance: truth.range, detected: report.is_some() });
    if let Some(seen) = report {
        samples.reports.push(ReportError {
            distance: truth.range,
            range: Some(seen.distance - truth.range),
            bearing: angle_difference(seen.bearing, truth.bearing),
        });
    }
}

/// Renders `frames` random game views (seed `seed`) and gathers the sightings and reports of the
/// ball and of the robots, in that order.
pub fn gather_object_reports(
    frames: usize,
    seed: u64,
    field: &Field,
    mut progress: impl FnMut(usize),
) -> Result<[KindSamples; 2], SimError> {
    let appearance = RenderParameters::default().robot_appearance;
    let shape = BodyShape::new(&appearance);
    let mut vision = RenderedPerception::new(field)?;
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let [mut ball_samples, mut robot_samples] = [KindSamples::default(), KindSamples::default()];
    for frame in 0..frames {
        let scene = random_scene(field, &mut rng);
        let percepts = vision.perceive(&scene, &mut rng)?;
        let camera = scene.camera();
        let robots: Vec<_> = scene.robots().iter().map(|robot| robot.robot_to_field).collect();
        let sight =
            Sight::new(&camera, scene.viewer().robot_to_field, IN_VIEW_MARGIN, RobotBodies::new(&shape, &robots));
        if let Some(ball) = scene.ball_in_field().and_then(|ball| ball_in_view(ball, field.ball.radius(), &sight)) {
            add_sighting(&mut ball_samples, &ball, percepts.ball.as_ref());
        }
        let mut unmatched: Vec<&RobotPercept> = percepts.robots.iter().collect();
        let mut in_view = robots_in_view(&appearance, &sight);
        in_view.sort_by(|a, b| a.place.range.total_cmp(&b.place.range));
        for robot in in_view {
            let team = scene.robots()[robot.robot].team.field_color();
            let off = |percept: &RobotPercept| angle_difference(percept.object.bearing, robot.place.bearing).abs();
            let nearest = unmatched
                .iter()
                .enumerate()
                .filter(|(_, percept)| percept.team == team && off(percept) < ROBOT_MATCH_BEARING)
                .min_by(|(_, a), (_, b)| off(a).total_cmp(&off(b)))
                .map(|(index, _)| index);
            let report = nearest.map(|index| unmatched.swap_remove(index));
            add_sighting(&mut robot_samples, &robot.place, report.map(|percept| &percept.object));
        }
        progress(frame + 1);
    }
    Ok([ball_samples, robot_samples])
}
