//! The samples the observation model is fitted to: random views from the localization evaluation's
//! head scan, on a field with no ball and no other robots, rendered and run through the whole
//! vision; each marker or goal edge it reports is compared with where that landmark truly is, and
//! each landmark fully in view is a sighting, reported or not.

use cmpack_agent::PerceptLandmarks;
use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_field::{Field, LandmarkKind};
use cmpack_geometry::{Isometry2, angle_difference};
use cmpack_localization::LandmarkMap;
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;

use crate::SimError;
use crate::localization_eval::{LocalizationEvalParameters, random_place};
use crate::perception::{
    BodyShape, IN_VIEW_MARGIN, KindSamples, RenderedPerception, ReportError, RobotBodies, Sight, Sighting,
    landmarks_in_view,
};
use crate::render::{RenderParameters, Scene, Viewer};

/// Renders `frames` random views (seed `seed`) and gathers the reports of markers and goal edges.
pub fn gather_landmark_reports(
    frames: usize,
    seed: u64,
    field: &Field,
    parameters: &LocalizationEvalParameters,
    mut progress: impl FnMut(usize),
) -> Result<[KindSamples; 2], SimError> {
    let head_geometry = HeadGeometry::default();
    let map = LandmarkMap::from_field(field);
    let percept_landmarks = PerceptLandmarks::new(field, &map);
    let mut vision = RenderedPerception::new(field)?;
    let no_robots = BodyShape::new(&RenderParameters::default().robot_appearance);
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let mut samples = [KindSamples::default(), KindSamples::default()];
    let slot = |kind: LandmarkKind| usize::from(kind != LandmarkKind::Marker);
    for frame in 0..frames {
        let place = random_place(field, parameters.field_margin, &mut rng).ok_or_else(|| SimError::NoPlace {
            what: "a view",
            why: format!("field_margin = {} m leaves no room on the carpet", parameters.field_margin),
        })?;
        let robot_to_field =
            Isometry2::from_origin_and_heading(place, rng.random_range(-std::f64::consts::PI..std::f64::consts::PI));
        let scan = &parameters.head_scan;
        let tilt = rng.random_range(scan.low_tilt..=scan.high_tilt);
        let pan = rng.random_range(-scan.pan_amplitude..=scan.pan_amplitude);
        let posture = BodyPosture::default();
        let head = HeadAngles::new(tilt, pan, 0.0, &head_geometry)?;
        let scene = Scene::new(
            field.clone(),
            head_geometry.clone(),
            Viewer { robot_to_field, posture, head },
            None,
            Vec::new(),
        )?;
        let observations = percept_landmarks.observations(&vision.perceive(&scene, &mut rng)?);
        let camera = scene.camera();
        let sight = Sight::new(&camera, robot_to_field, IN_VIEW_MARGIN, RobotBodies::new(&no_robots, &[]));
        for landmark in landmarks_in_view(field, &map, &sight) {
            let detected = observations.iter().any(|seen| seen.landmark == landmark.landmark);
            samples[slot(landmark.kind)].sightings.push(Sighting { distance: landmark.range, detected });
        }
        for observation in &observations {
            let Some(landmark) = map.get(observation.landmark) else { continue };
            let in_robot = robot_to_field.inverse_transform(landmark.position).coords();
            let (distance, bearing) = (in_robot.norm(), in_robot.angle());
            samples[slot(landmark.kind)].reports.push(ReportError {
                distance,
                range: observation.range.map(|range| range - distance),
                bearing: angle_difference(observation.bearing, bearing),
            });
        }
        progress(frame + 1);
    }
    Ok(samples)
}
