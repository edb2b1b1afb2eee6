//! A robot on the default field that sees every landmark within a camera's field of view, with
//! Gaussian noise of the default observation model, for the filters' tests.

use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2, angle_difference};
use cmpack_localization::{LandmarkMap, LandmarkObservation, Localizer, ObservationModel, Odometry};
use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;

/// Half the ERS-210 camera's horizontal field of view, radians.
pub const HALF_VIEW: f64 = 0.5027;

/// The landmarks a robot at `robot_to_field` with its head panned by `pan` sees, noisy.
pub fn observations(
    robot_to_field: &Isometry2<Robot, FieldFrame>,
    pan: f64,
    rng: &mut Pcg64Mcg,
) -> Vec<LandmarkObservation> {
    let map = LandmarkMap::from_field(&Field::default());
    let model = ObservationModel::default();
    map.iter()
        .filter_map(|(id, landmark)| {
            let in_robot = robot_to_field.inverse_transform(landmark.position);
            let (distance, bearing) = (in_robot.coords().norm(), in_robot.coords().angle());
            if angle_difference(bearing, pan).abs() > HALF_VIEW || distance < 0.3 {
                return None;
            }
            let noise = model.noise(landmark.kind);
            let range_noise: f64 = rng.sample(StandardNormal);
            let bearing_noise: f64 = rng.sample(StandardNormal);
            Some(LandmarkObservation {
                landmark: id,
                range: Some(distance + noise.range.at(distance) * range_noise),
                bearing: bearing + noise.bearing.at(distance) * bearing_noise,
            })
        })
        .collect()
}

/// Errors of an estimate against the truth: metres and radians.
pub fn errors(filter: &dyn Localizer, truth: &Isometry2<Robot, FieldFrame>) -> (f64, f64) {
    let estimate = filter.estimate().robot_to_field();
    (estimate.origin().distance(&truth.origin()), angle_difference(estimate.theta(), truth.theta()).abs())
}

/// Runs `seconds` of a robot standing at `robot_to_field` and sweeping its head from side to side
/// (25 camera frames a second, odometry of standing still between them); the filter's errors at the end.
pub fn stand_and_look(
    filter: &mut dyn Localizer,
    robot_to_field: &Isometry2<Robot, FieldFrame>,
    seconds: f64,
    seed: u64,
) -> (f64, f64) {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let frames = (seconds * 25.0) as usize;
    for frame in 0..frames {
        let pan = 1.4 * (frame as f64 * 0.08).sin();
        filter.motion_update(&Odometry::identity());
        filter.sensor_update(&observations(robot_to_field, pan, &mut rng));
    }
    errors(filter, robot_to_field)
}

/// A random pose on the carpet, away from the walls.
pub fn random_pose(rng: &mut Pcg64Mcg) -> Isometry2<Robot, FieldFrame> {
    let position = Point2::<FieldFrame>::new(rng.random_range(-1.8..1.8), rng.random_range(-1.1..1.1));
    Isometry2::from_origin_and_heading(position, rng.random_range(-3.1..3.1))
}
