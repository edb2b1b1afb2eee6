//! PCBL (the CMPack'02 report, section 2): a Gaussian over position and another over heading,
//! moved by odometry and updated landmark by landmark from the range, bearing and implied-heading
//! constraints, with a check that takes the robot as moved when the landmarks keep disagreeing.

use cmpack_field::Field;
use cmpack_geometry::frames::Field as FieldFrame;
use cmpack_geometry::{AngleGaussian, Gaussian2, Point2, Vector2, angle_difference};
use nalgebra::Rotation2;

use crate::pcbl::constraints::{
    bearing_constraint, implied_heading, nearest_on_sight_line, predicted_bearing, range_constraint,
};
use crate::{
    LandmarkId, LandmarkMap, LandmarkObservation, Localizer, MotionModel, ObservationModel, Odometry, PcblParameters,
    PoseEstimate, Start, is_plausible_step, usable_range,
};

/// The PCBL filter.
#[derive(Debug, Clone)]
pub struct Pcbl {
    map: LandmarkMap,
    observation_model: ObservationModel,
    motion_model: MotionModel,
    parameters: PcblParameters,
    position: Gaussian2<FieldFrame>,
    heading: AngleGaussian,
    disagreeing_frames: u32,
    moves_detected: u32,
    /// The landmarks fused since the start or the last detected move.
    landmarks_since_reset: Vec<LandmarkId>,
    /// The start was given, so the belief is trusted before any landmark (until a move is detected).
    start_was_known: bool,
}

/// One observation, looked up: where its landmark is and how noisy it is at this distance.
struct Sighting {
    id: LandmarkId,
    landmark: Point2<FieldFrame>,
    range: Option<f64>,
    bearing: f64,
    range_deviation: f64,
    bearing_deviation: f64,
}

impl Pcbl {
    /// A filter over the landmarks of `field`, starting from `start`.
    pub fn new(
        field: &Field,
        observation_model: ObservationModel,
        motion_model: MotionModel,
        parameters: PcblParameters,
        start: Start,
    ) -> Self {
        let belief = start.gaussian(field);
        Self {
            map: LandmarkMap::from_field(field),
            observation_model,
            motion_model,
            parameters,
            position: belief.position,
            heading: AngleGaussian::new(belief.heading, belief.heading_variance),
            disagreeing_frames: 0,
            moves_detected: 0,
            landmarks_since_reset: Vec::new(),
            start_was_known: matches!(start, Start::Known { .. }),
        }
    }

    /// How many times the filter took the robot to have been picked up and moved.
    pub fn moves_detected(&self) -> u32 {
        self.moves_detected
    }

    fn sighting(&self, observation: &LandmarkObservation) -> Option<Sighting> {
        let landmark = self.map.get(observation.landmark)?;
        let range = usable_range(observation)?;
        let distance = range.unwrap_or_else(|| landmark.position.distance(&self.position.mean));
        let noise = self.observation_model.noise(landmark.kind);
        Some(Sighting {
            id: observation.landmark,
            landmark: landmark.position,
            range,
            bearing: observation.bearing,
            range_deviation: noise.range.at(distance).max(self.parameters.min_range_deviation_fraction * distance),
            bearing_deviation: noise.bearing.at(distance).max(self.parameters.min_bearing_deviation),
        })
    }

    /// The larger of the range's and the bearing's squared distance from what the prior predicts,
    /// in variances of prediction and measurement together.
    fn disagreement(&self, sighting: &Sighting) -> f64 {
        let offset = sighting.landmark - self.position.mean;
        let distance = offset.norm().max(self.parameters.min_bearing_distance);
        let towards = offset / distance;
        let range_disagreement = sighting.range.map_or(0.0, |range| {
            let variance = sighting.range_deviation.powi(2) + self.position.variance_along(&towards);
            (range - offset.norm()).powi(2) / variance
        });
        let across = Vector2::new(-towards.y, towards.x);
        let bearing_variance = sighting.bearing_deviation.powi(2)
            + self.heading.variance()
            + self.position.variance_along(&across) / distance.powi(2);
        let predicted = predicted_bearing(sighting.landmark, self.position.mean, self.heading.mean());
        range_disagreement.max(angle_difference(sighting.bearing, predicted).powi(2) / bearing_variance)
    }

    /// The three updates of one landmark: range, bearing, then the heading the bearing implies.
    fn update_with(&mut self, sighting: &Sighting) {
        if let Some(circle) = self.range_constraint_of(sighting) {
            self.fuse_position(&circle);
        }
        let line = self.bearing_constraint_of(sighting);
        self.fuse_position(&line);
        let offset = sighting.landmark - self.position.mean;
        let distance = offset.norm().max(self.parameters.min_bearing_distance);
        let across = Vector2::new(-offset.y, offset.x) / distance;
        let heading_variance =
            sighting.bearing_deviation.powi(2) + self.position.variance_along(&across) / distance.powi(2);
        let heading = implied_heading(sighting.landmark, self.position.mean, sighting.bearing);
        self.heading = self.heading.fuse(heading, heading_variance);
    }

    /// The Gaussian of the range's circle, touching it nearest the current mean.
    fn range_constraint_of(&self, sighting: &Sighting) -> Option<Gaussian2<FieldFrame>> {
        let range = sighting.range?;
        let sight_angle = self.heading.mean() + sighting.bearing;
        let away_if_at_landmark = Vector2::new(-sight_angle.cos(), -sight_angle.sin());
        let along = self.parameters.range_along_per_metre * range.max(self.parameters.min_bearing_distance);
        Some(range_constraint(
            sighting.landmark,
            range,
            self.position.mean,
            away_if_at_landmark,
            sighting.range_deviation,
            along,
        ))
    }

    /// The Gaussian of the bearing's sight line, through its point nearest the current mean; its
    /// thickness takes the heading's uncertainty as well as the bearing's.
    fn bearing_constraint_of(&self, sighting: &Sighting) -> Gaussian2<FieldFrame> {
        let sight_angle = self.heading.mean() + sighting.bearing;
        let (nearest, distance) = nearest_on_sight_line(sighting.landmark, sight_angle, self.position.mean);
        let distance = distance.max(self.parameters.min_bearing_distance);
        let angle_deviation = (sighting.bearing_deviation.powi(2) + self.heading.variance()).sqrt();
        bearing_constraint(
            nearest,
            sight_angle,
            distance * angle_deviation,
            self.parameters.bearing_along_per_metre * distance,
        )
    }

    /// The range and bearing constraints one observation would put on the current belief (the
    /// range's only when it has one), as the update would fuse them: for figures and tests.
    pub fn constraints_of(
        &self,
        observation: &LandmarkObservation,
    ) -> Option<(Option<Gaussian2<FieldFrame>>, Gaussian2<FieldFrame>)> {
        let sighting = self.sighting(observation)?;
        Some((self.range_constraint_of(&sighting), self.bearing_constraint_of(&sighting)))
    }

    fn fuse_position(&mut self, constraint: &Gaussian2<FieldFrame>) {
        if let Some(posterior) = self.position.fuse(constraint).filter(Gaussian2::is_finite) {
            self.position = posterior;
        }
    }

    /// Raises the position and heading deviations to at least these floors, metres and radians.
    fn raise_deviations_to(&mut self, position_floor: f64, heading_floor: f64) {
        self.position = self.position.with_min_deviation(position_floor);
        if self.heading.variance() < heading_floor.powi(2) {
            self.heading = AngleGaussian::new(self.heading.mean(), heading_floor.powi(2));
        }
    }

    /// True when the belief rests on enough different landmarks to be trusted: until then, one
    /// landmark's range and bearing fit a whole circle of poses, and the separate Gaussians would
    /// settle on one of them as if it were certain.
    fn rests_on_enough_landmarks(&self) -> bool {
        self.start_was_known || self.landmarks_since_reset.len() >= self.parameters.min_landmarks_to_trust as usize
    }
}

impl Localizer for Pcbl {
    fn motion_update(&mut self, odometry: &Odometry) {
        if !is_plausible_step(odometry) {
            return;
        }
        let heading = self.heading.mean();
        let rotation = Rotation2::new(heading);
        let step = rotation * nalgebra::Vector2::new(odometry.x(), odometry.y());
        let noise = self.motion_model.noise(odometry);
        let rotation = rotation.into_inner();
        // The heading's uncertainty swings the step sideways: the step's derivative by the heading.
        let swing = nalgebra::Vector2::new(-step.y, step.x);
        self.position = Gaussian2::new(
            self.position.mean + Vector2::wrap(step),
            self.position.covariance
                + rotation * noise.position_covariance_in_robot * rotation.transpose()
                + swing * swing.transpose() * self.heading.variance(),
        );
        self.heading = self.heading.turned(odometry.theta(), noise.heading_variance);
    }

    fn sensor_update(&mut self, observations: &[LandmarkObservation]) {
        let sightings: Vec<Sighting> = observations.iter().filter_map(|o| self.sighting(o)).collect();
        if sightings.is_empty() {
            return;
        }
        let gate = self.parameters.teleport_gate.powi(2);
        let agrees: Vec<bool> = sightings.iter().map(|sighting| self.disagreement(sighting) <= gate).collect();
        self.disagreeing_frames = if agrees.contains(&false) { self.disagreeing_frames + 1 } else { 0 };
        let moved = self.disagreeing_frames >= self.parameters.teleport_frames;
        if moved {
            self.disagreeing_frames = 0;
            self.moves_detected += 1;
            self.landmarks_since_reset.clear();
            self.start_was_known = false;
            self.raise_deviations_to(
                self.parameters.teleport_position_deviation,
                self.parameters.teleport_heading_deviation,
            );
        }
        for (sighting, agrees) in sightings.iter().zip(agrees) {
            if agrees || moved {
                self.update_with(sighting);
                if !self.landmarks_since_reset.contains(&sighting.id) {
                    self.landmarks_since_reset.push(sighting.id);
                }
            }
        }
        let (teleport_position, teleport_heading) =
            (self.parameters.teleport_position_deviation, self.parameters.teleport_heading_deviation);
        if self.rests_on_enough_landmarks() {
            self.raise_deviations_to(self.parameters.min_position_deviation, self.parameters.min_heading_deviation);
        } else {
            self.raise_deviations_to(teleport_position, teleport_heading);
        }
    }

    fn estimate(&self) -> PoseEstimate {
        PoseEstimate {
            position: self.position,
            heading: self.heading.mean(),
            heading_variance: self.heading.variance(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::Isometry2;

    /// A filter near a known pose, taking the observations at the fitted model's deviations (no floors).
    fn filter_at(x: f64, y: f64, heading: f64, position_deviation: f64, heading_deviation: f64) -> Pcbl {
        let start =
            Start::Known { robot_to_field: Isometry2::new(x, y, heading), position_deviation, heading_deviation };
        let parameters = PcblParameters {
            min_range_deviation_fraction: 0.0,
            min_bearing_deviation: 0.0,
            ..PcblParameters::default()
        };
        Pcbl::new(&Field::default(), ObservationModel::default(), MotionModel::default(), parameters, start)
    }

    fn landmark(name: &str) -> (usize, Point2<FieldFrame>) {
        let map = LandmarkMap::from_field(&Field::default());
        let id = map.find(name).unwrap();
        (id, map.get(id).unwrap().position)
    }

    #[test]
    fn a_range_to_a_landmark_straight_ahead_moves_the_mean_towards_the_truth_across_the_circle_only() {
        // With the heading unknown, the bearing says nothing about the position: only the circle does.
        let (id, goal_post) = landmark("attacked-goal-left-edge");
        let truth = Point2::new(goal_post.x - 2.0, goal_post.y);
        let mut filter = filter_at(truth.x - 0.3, truth.y, 0.0, 0.3, std::f64::consts::PI);
        let before = filter.estimate().position;
        filter.sensor_update(&[LandmarkObservation { landmark: id, range: Some(2.0), bearing: 0.0 }]);
        let after = filter.estimate().position;
        assert!(after.mean.distance(&truth) < 0.1 * before.mean.distance(&truth), "{:?}", after.mean);
        let (along_x, along_y) = (Vector2::new(1.0, 0.0), Vector2::new(0.0, 1.0));
        assert!(after.variance_along(&along_x) < 0.1 * before.variance_along(&along_x), "{after:?}");
        assert!(after.variance_along(&along_y) > 0.9 * before.variance_along(&along_y));
    }

    #[test]
    fn a_bearing_alone_narrows_the_position_across_the_sight_line_and_fixes_the_heading() {
        let (id, marker) = landmark("halfway-left");
        let truth = Point2::<FieldFrame>::new(marker.x, marker.y - 1.5);
        let mut filter = filter_at(truth.x + 0.2, truth.y, std::f64::consts::FRAC_PI_2 + 0.1, 0.3, 0.3);
        let before = filter.estimate();
        filter.sensor_update(&[LandmarkObservation { landmark: id, range: None, bearing: 0.0 }]);
        let after = filter.estimate();
        let (across, along) = (Vector2::new(1.0, 0.0), Vector2::new(0.0, 1.0));
        assert!(after.position.variance_along(&across) < 0.8 * before.position.variance_along(&across));
        assert!(after.position.variance_along(&along) > 0.9 * before.position.variance_along(&along));
        assert!(after.heading_variance < before.heading_variance);
        let implied = implied_heading(marker, after.position.mean, 0.0);
        assert!(angle_difference(after.heading, implied).abs() < 0.05, "{} vs {implied}", after.heading);
    }

    #[test]
    fn odometry_moves_the_mean_in_the_robot_frame_and_grows_the_uncertainty() {
        let mut filter = filter_at(1.0, 0.0, std::f64::consts::FRAC_PI_2, 0.05, 0.05);
        let before = filter.estimate();
        for _ in 0..10 {
            filter.motion_update(&Odometry::new(0.01, 0.0, 0.01));
        }
        let after = filter.estimate();
        assert!(after.position.mean.distance(&Point2::new(1.0, 0.1)) < 0.01, "{:?}", after.position.mean);
        assert!((after.heading - before.heading - 0.1).abs() < 1e-12);
        assert!(after.position.covariance.trace() > before.position.covariance.trace());
        assert!(after.heading_variance > before.heading_variance);
    }

    #[test]
    fn landmarks_that_keep_disagreeing_take_the_robot_as_moved() {
        let (id, marker) = landmark("attacked-left");
        let mut filter = filter_at(-1.0, 0.0, 0.0, 0.02, 0.02);
        let moved_to = Point2::new(marker.x - 0.5, marker.y - 1.0);
        let seen = |position: Point2<FieldFrame>| LandmarkObservation {
            landmark: id,
            range: Some(marker.distance(&position)),
            bearing: predicted_bearing(marker, position, 0.0),
        };
        filter.sensor_update(&[seen(Point2::new(-1.0, 0.0))]);
        assert_eq!(filter.moves_detected(), 0);
        for _ in 0..PcblParameters::default().teleport_frames {
            filter.sensor_update(&[seen(moved_to)]);
        }
        assert_eq!(filter.moves_detected(), 1);
        assert!(filter.estimate().position.ellipse_axes().minor_deviation >= 1.0);
    }
}
