//! Monte Carlo localization with sensor resetting (after Lenser and Veloso): particles moved by
//! sampled odometry noise, weighted by the landmarks' likelihood, resampled by the low-variance
//! method, and, when the likelihood collapses, partly drawn anew from what the landmarks say.

use cmpack_field::Field;
use cmpack_geometry::frames::Field as FieldFrame;
use cmpack_geometry::{Gaussian2, Point2, angle_difference, normalize_angle};
use nalgebra::Matrix2;
use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;

use crate::pcbl::constraints::{implied_heading, predicted_bearing};
use crate::{
    LandmarkMap, LandmarkObservation, Localizer, MotionModel, ObservationModel, Odometry, ParticleParameters,
    PoseEstimate, Start, is_plausible_step, usable_range,
};

/// One pose hypothesis and its weight.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Particle {
    x: f64,
    y: f64,
    theta: f64,
    weight: f64,
}

/// One observation, looked up, with the deviations its likelihood uses.
struct Sighting {
    landmark: Point2<FieldFrame>,
    range: Option<f64>,
    bearing: f64,
    range_deviation: f64,
    bearing_deviation: f64,
}

impl Sighting {
    /// `-2 ln` of the likelihood of a robot at `(x, y)` facing `theta` making this observation.
    fn squared_error(&self, x: f64, y: f64, theta: f64) -> f64 {
        let position = Point2::new(x, y);
        let bearing_error = angle_difference(self.bearing, predicted_bearing(self.landmark, position, theta));
        let range_error =
            self.range.map_or(0.0, |range| (range - self.landmark.distance(&position)) / self.range_deviation);
        range_error * range_error + (bearing_error / self.bearing_deviation).powi(2)
    }
}

/// The particle filter.
#[derive(Debug, Clone)]
pub struct ParticleFilter {
    map: LandmarkMap,
    field: Field,
    observation_model: ObservationModel,
    motion_model: MotionModel,
    parameters: ParticleParameters,
    particles: Vec<Particle>,
    survivors: Vec<Particle>,
    rng: Pcg64Mcg,
    particles_reset: u64,
}

impl ParticleFilter {
    /// A filter over the landmarks of `field`, its particles drawn from `start` with the random stream `seed`.
    pub fn new(
        field: &Field,
        observation_model: ObservationModel,
        motion_model: MotionModel,
        parameters: ParticleParameters,
        start: Start,
        seed: u64,
    ) -> Self {
        let mut filter = Self {
            map: LandmarkMap::from_field(field),
            field: field.clone(),
            observation_model,
            motion_model,
            parameters,
            particles: Vec::with_capacity(parameters.particles),
            survivors: Vec::with_capacity(parameters.particles),
            rng: Pcg64Mcg::seed_from_u64(seed),
            particles_reset: 0,
        };
        let weight = 1.0 / parameters.particles as f64;
        for _ in 0..parameters.particles {
            let (x, y, theta) = match start {
                Start::Unknown => {
                    let (x, y) = filter.uniform_on_carpet();
                    (x, y, filter.rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
                }
                Start::Known { robot_to_field, position_deviation, heading_deviation } => (
                    robot_to_field.x() + position_deviation * filter.normal(),
                    robot_to_field.y() + position_deviation * filter.normal(),
                    normalize_angle(robot_to_field.theta() + heading_deviation * filter.normal()),
                ),
            };
            filter.particles.push(Particle { x, y, theta, weight });
        }
        filter
    }

    /// How many particles were drawn anew from observations so far.
    pub fn particles_reset(&self) -> u64 {
        self.particles_reset
    }

    fn normal(&mut self) -> f64 {
        self.rng.sample(StandardNormal)
    }

    fn uniform_on_carpet(&mut self) -> (f64, f64) {
        let (half_length, half_width) = (self.field.half_length(), self.field.half_width());
        loop {
            let x = self.rng.random_range(-half_length..=half_length);
            let y = self.rng.random_range(-half_width..=half_width);
            if self.field.contains(x, y) {
                return (x, y);
            }
        }
    }

    fn sighting(&self, observation: &LandmarkObservation) -> Option<Sighting> {
        let landmark = self.map.get(observation.landmark)?;
        let range = usable_range(observation)?;
        let noise = self.observation_model.noise(landmark.kind);
        let distance = range.unwrap_or(1.0);
        let parameters = &self.parameters;
        Some(Sighting {
            landmark: landmark.position,
            range,
            bearing: observation.bearing,
            range_deviation: noise.range.at(distance).max(parameters.min_range_deviation_fraction * distance),
            bearing_deviation: noise.bearing.at(distance).max(parameters.min_bearing_deviation),
        })
    }

    /// The likelihood of a pose making these observations, each with its chance of being a
    /// misreading, and the frame's likelihood without that chance (`exp(-z^2 / 2)` with `z^2` the
    /// mean over the observations), which tells whether the particles still explain what is seen.
    fn likelihood(&self, sightings: &[Sighting], x: f64, y: f64, theta: f64) -> (f64, f64) {
        if !self.field.contains(x, y) {
            return (0.0, 0.0);
        }
        let outlier = self.parameters.outlier_probability;
        let (mut robust, mut squared_errors) = (1.0, 0.0);
        for sighting in sightings {
            let squared_error = sighting.squared_error(x, y, theta);
            robust *= (1.0 - outlier) * (-0.5 * squared_error).exp() + outlier;
            squared_errors += squared_error;
        }
        (robust, (-0.5 * squared_errors / sightings.len().max(1) as f64).exp())
    }

    /// A pose drawn from what `sightings` say: on the circle (or anywhere, without a range) of one
    /// of them, facing so as to see it at its bearing, the likeliest of a few tries by all of them.
    fn drawn_from(&mut self, sightings: &[Sighting]) -> Particle {
        let mut best = Particle { x: 0.0, y: 0.0, theta: 0.0, weight: -1.0 };
        for _ in 0..self.parameters.reset_tries {
            let sighting = &sightings[self.rng.random_range(0..sightings.len())];
            let (x, y) = match sighting.range {
                Some(range) => {
                    let radius = (range + sighting.range_deviation * self.normal()).max(0.0);
                    let angle = self.rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
                    (sighting.landmark.x + radius * angle.cos(), sighting.landmark.y + radius * angle.sin())
                }
                None => self.uniform_on_carpet(),
            };
            let bearing = sighting.bearing + sighting.bearing_deviation * self.normal();
            let theta = implied_heading(sighting.landmark, Point2::new(x, y), bearing);
            let (weight, _) = self.likelihood(sightings, x, y, theta);
            if weight > best.weight {
                best = Particle { x, y, theta, weight };
            }
        }
        best
    }

    /// Low-variance resampling of `count` particles by weight into `survivors`, jittered.
    fn resample(&mut self, count: usize) {
        self.survivors.clear();
        let total: f64 = self.particles.iter().map(|particle| particle.weight).sum();
        if count == 0 || total <= 0.0 {
            return;
        }
        let step = total / count as f64;
        let mut pointer = self.rng.random_range(0.0..step);
        let (mut index, mut cumulative) = (0, self.particles[0].weight);
        for _ in 0..count {
            while cumulative < pointer && index + 1 < self.particles.len() {
                index += 1;
                cumulative += self.particles[index].weight;
            }
            self.survivors.push(self.particles[index]);
            pointer += step;
        }
        let (position_jitter, heading_jitter) =
            (self.parameters.jitter_position_deviation, self.parameters.jitter_heading_deviation);
        for index in 0..self.survivors.len() {
            let (dx, dy, dtheta) = (self.normal(), self.normal(), self.normal());
            let particle = &mut self.survivors[index];
            particle.x += position_jitter * dx;
            particle.y += position_jitter * dy;
            particle.theta = normalize_angle(particle.theta + heading_jitter * dtheta);
        }
    }
}

impl Localizer for ParticleFilter {
    fn motion_update(&mut self, odometry: &Odometry) {
        if !is_plausible_step(odometry) {
            return;
        }
        let noise = self.motion_model.noise(odometry);
        let forward_deviation = noise.position_covariance_in_robot[(0, 0)].sqrt();
        let sideways_deviation = noise.position_covariance_in_robot[(1, 1)].sqrt();
        let heading_deviation = noise.heading_variance.sqrt();
        for index in 0..self.particles.len() {
            let dx = odometry.x() + forward_deviation * self.normal();
            let dy = odometry.y() + sideways_deviation * self.normal();
            let dtheta = odometry.theta() + heading_deviation * self.normal();
            let particle = &mut self.particles[index];
            let (sin, cos) = particle.theta.sin_cos();
            particle.x += cos * dx - sin * dy;
            particle.y += sin * dx + cos * dy;
            particle.theta = normalize_angle(particle.theta + dtheta);
        }
    }

    fn sensor_update(&mut self, observations: &[LandmarkObservation]) {
        let sightings: Vec<Sighting> = observations.iter().filter_map(|o| self.sighting(o)).collect();
        if sightings.is_empty() {
            return;
        }
        let (mut weighted_likelihood, mut weighted_fit, mut prior_total) = (0.0, 0.0, 0.0);
        for index in 0..self.particles.len() {
            let Particle { x, y, theta, weight } = self.particles[index];
            let (likelihood, fit) = self.likelihood(&sightings, x, y, theta);
            weighted_likelihood += weight * likelihood;
            weighted_fit += weight * fit;
            prior_total += weight;
            self.particles[index].weight = weight * likelihood;
        }
        let mean_likelihood = if prior_total > 0.0 { weighted_fit / prior_total } else { 0.0 };
        let count = self.particles.len();
        let reset_fraction = (1.0 - mean_likelihood / self.parameters.reset_below_likelihood)
            .clamp(0.0, self.parameters.max_reset_fraction);
        let reset_count =
            if weighted_likelihood > 0.0 { (reset_fraction * count as f64).round() as usize } else { count };
        let squares: f64 = self.particles.iter().map(|particle| particle.weight * particle.weight).sum();
        let effective = if squares > 0.0 { weighted_likelihood * weighted_likelihood / squares } else { 0.0 };
        if reset_count == 0 && effective >= self.parameters.resample_below * count as f64 {
            for particle in &mut self.particles {
                particle.weight /= weighted_likelihood;
            }
            return;
        }
        self.resample(count - reset_count);
        for _ in self.survivors.len()..count {
            let particle = self.drawn_from(&sightings);
            self.survivors.push(particle);
        }
        self.particles_reset += reset_count as u64;
        std::mem::swap(&mut self.particles, &mut self.survivors);
        let weight = 1.0 / count as f64;
        for particle in &mut self.particles {
            particle.weight = weight;
        }
    }

    fn estimate(&self) -> PoseEstimate {
        let cluster = self.densest_cluster();
        let total: f64 = cluster.iter().map(|particle| particle.weight).sum();
        let share =
            |particle: &Particle| if total > 0.0 { particle.weight / total } else { 1.0 / cluster.len() as f64 };
        let (mut x, mut y, mut sin, mut cos) = (0.0, 0.0, 0.0, 0.0);
        for particle in &cluster {
            let w = share(particle);
            x += w * particle.x;
            y += w * particle.y;
            sin += w * particle.theta.sin();
            cos += w * particle.theta.cos();
        }
        let heading = if sin == 0.0 && cos == 0.0 { 0.0 } else { sin.atan2(cos) };
        // The spread is that of every particle about the cluster's mean: a belief that is still
        // everywhere must not look certain because its densest square is small.
        let all: f64 = self.particles.iter().map(|particle| particle.weight).sum();
        let share =
            |particle: &Particle| if all > 0.0 { particle.weight / all } else { 1.0 / self.particles.len() as f64 };
        let (mut covariance, mut heading_variance) = (Matrix2::zeros(), 0.0);
        for particle in &self.particles {
            let w = share(particle);
            let offset = nalgebra::Vector2::new(particle.x - x, particle.y - y);
            covariance += offset * offset.transpose() * w;
            heading_variance += w * angle_difference(particle.theta, heading).powi(2);
        }
        PoseEstimate {
            position: Gaussian2::new(Point2::new(x, y), covariance),
            heading: normalize_angle(heading),
            heading_variance,
        }
    }
}

impl ParticleFilter {
    /// The particles in the square of `estimate_cells` grid cells a side that holds the most weight.
    fn densest_cluster(&self) -> Vec<Particle> {
        let (cell, span) = (self.parameters.estimate_cell, self.parameters.estimate_cells as i64);
        let (columns, rows) = (
            (2.0 * self.field.half_length() / cell).ceil() as i64 + 1,
            (2.0 * self.field.half_width() / cell).ceil() as i64 + 1,
        );
        let cell_of = |particle: &Particle| {
            let column = ((particle.x + self.field.half_length()) / cell).floor() as i64;
            let row = ((particle.y + self.field.half_width()) / cell).floor() as i64;
            (column.clamp(0, columns - 1), row.clamp(0, rows - 1))
        };
        let mut weights = vec![0.0; (columns * rows) as usize];
        for particle in &self.particles {
            let (column, row) = cell_of(particle);
            weights[(row * columns + column) as usize] += particle.weight;
        }
        let mut best = (0, 0, f64::NEG_INFINITY);
        for row in 0..=(rows - span).max(0) {
            for column in 0..=(columns - span).max(0) {
                let weight: f64 = (row..(row + span).min(rows))
                    .flat_map(|r| (column..(column + span).min(columns)).map(move |c| (r, c)))
                    .map(|(r, c)| weights[(r * columns + c) as usize])
                    .sum();
                if weight > best.2 {
                    best = (column, row, weight);
                }
            }
        }
        let (first_column, first_row, _) = best;
        let cluster: Vec<Particle> = self
            .particles
            .iter()
            .filter(|particle| {
                let (column, row) = cell_of(particle);
                (first_column..first_column + span).contains(&column) && (first_row..first_row + span).contains(&row)
            })
            .copied()
            .collect();
        if cluster.is_empty() { self.particles.clone() } else { cluster }
    }
}
