//! Following a potential down (report 4.3): sample points one step around the current point, in
//! evenly spread directions and down the slope those samples approximate; move to the lowest if it
//! is lower, else shrink the step; stop when the step would fall under the smallest, at a point
//! that no sampled neighbour undercuts: a local minimum.

use cmpack_config::{InvalidField, checks};
use cmpack_geometry::frames::Field as FieldFrame;
use cmpack_geometry::{Point2, Vector2};
use serde::{Deserialize, Serialize};

/// The descent's constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DescentParameters {
    /// The first sampling radius, metres.
    pub step: f64,
    /// How many points are sampled around the current one, evenly spread from +x.
    pub directions: u32,
    /// The step is multiplied by this when no sampled point is lower.
    pub shrink: f64,
    /// The descent stops when the step would fall under this, metres.
    pub smallest_step: f64,
    /// At most this many samplings (moves and shrinks together).
    pub max_iterations: u32,
}

impl Default for DescentParameters {
    fn default() -> Self {
        Self { step: 0.05, directions: 16, shrink: 0.5, smallest_step: 0.005, max_iterations: 2000 }
    }
}

/// Most directions a descent samples, so that one sampling stays cheap.
const MAX_DIRECTIONS: u32 = 360;
/// Most samplings a descent takes, so that a file cannot make it endless.
const MAX_ITERATIONS: u32 = 1_000_000;

impl DescentParameters {
    /// Steps positive and in order, the shrink a fraction, at least three directions.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        checks::positive(&format!("{field}.step"), self.step)?;
        checks::positive(&format!("{field}.smallest_step"), self.smallest_step)?;
        if self.smallest_step > self.step {
            return Err(InvalidField::new(
                format!("{field}.smallest_step"),
                format!("{} must be at most step ({})", self.smallest_step, self.step),
            ));
        }
        if !(self.shrink > 0.0 && self.shrink < 1.0) {
            return Err(InvalidField::new(format!("{field}.shrink"), format!("{} must be in (0, 1)", self.shrink)));
        }
        if !(3..=MAX_DIRECTIONS).contains(&self.directions) {
            return Err(InvalidField::new(
                format!("{field}.directions"),
                format!("{} must be from 3 to {MAX_DIRECTIONS}", self.directions),
            ));
        }
        if !(1..=MAX_ITERATIONS).contains(&self.max_iterations) {
            return Err(InvalidField::new(
                format!("{field}.max_iterations"),
                format!("{} must be from 1 to {MAX_ITERATIONS}", self.max_iterations),
            ));
        }
        Ok(())
    }
}

/// Why a descent stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DescentEnd {
    /// No point sampled at `step` metres around the end is lower: a local minimum.
    LocalMinimum {
        /// The sampling radius that found nothing lower, metres.
        step: f64,
    },
    /// The iterations ran out first.
    IterationLimit,
}

/// A descent: the points it moved through, each lower than the one before, and how it ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Descent {
    path: Vec<Point2<FieldFrame>>,
    potentials: Vec<f64>,
    end: DescentEnd,
}

impl Descent {
    /// The points moved through, field frame: the start first, the end last.
    pub fn path(&self) -> &[Point2<FieldFrame>] {
        &self.path
    }

    /// The potential at each point of the path.
    pub fn potentials(&self) -> &[f64] {
        &self.potentials
    }

    /// Where the descent stopped.
    pub fn end_point(&self) -> Point2<FieldFrame> {
        self.path[self.path.len() - 1]
    }

    /// The potential where it stopped.
    pub fn end_potential(&self) -> f64 {
        self.potentials[self.potentials.len() - 1]
    }

    /// Why it stopped.
    pub fn end(&self) -> DescentEnd {
        self.end
    }
}

/// Descends `potential` from `start` with `parameters` (which should be valid; a file's are).
pub fn descend(
    potential: impl Fn(Point2<FieldFrame>) -> f64,
    start: Point2<FieldFrame>,
    parameters: &DescentParameters,
) -> Descent {
    let directions = sampling_directions(parameters.directions);
    let mut descent =
        Descent { path: vec![start], potentials: vec![potential(start)], end: DescentEnd::IterationLimit };
    let (mut point, mut value, mut step) = (start, descent.potentials[0], parameters.step);
    for _ in 0..parameters.max_iterations {
        let (sample, sampled) = lowest_sample(&potential, point, value, step, &directions);
        if sampled < value {
            (point, value) = (sample, sampled);
            descent.path.push(point);
            descent.potentials.push(value);
        } else if step * parameters.shrink < parameters.smallest_step {
            descent.end = DescentEnd::LocalMinimum { step };
            break;
        } else {
            step *= parameters.shrink;
        }
    }
    descent
}

/// The lowest of the points sampled `step` around `point` (where the potential is `value`): one
/// in each direction, and one a step down the slope that those samples approximate (the report's
/// gradient; it finds the way along a valley between two linear terms, where no sampled
/// direction may lead down).
fn lowest_sample(
    potential: &impl Fn(Point2<FieldFrame>) -> f64,
    point: Point2<FieldFrame>,
    value: f64,
    step: f64,
    directions: &[Vector2<FieldFrame>],
) -> (Point2<FieldFrame>, f64) {
    let mut lowest = (point, value);
    let mut uphill = Vector2::zeros();
    for &direction in directions {
        let sample = point + direction * step;
        let sampled = potential(sample);
        if sampled < lowest.1 {
            lowest = (sample, sampled);
        }
        uphill += direction * (sampled - value);
    }
    if let Some(uphill) = uphill.try_normalize(0.0) {
        let sample = point - uphill * step;
        let sampled = potential(sample);
        if sampled < lowest.1 {
            lowest = (sample, sampled);
        }
    }
    lowest
}

/// `count` unit vectors evenly spread around the circle, the first along +x.
pub(super) fn sampling_directions(count: u32) -> Vec<Vector2<FieldFrame>> {
    (0..count)
        .map(|index| {
            let angle = std::f64::consts::TAU * f64::from(index) / f64::from(count);
            Vector2::new(angle.cos(), angle.sin())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walks_down_a_cone_to_its_tip() {
        let tip = Point2::new(0.7, -0.3);
        let descent = descend(|point| point.distance(&tip), Point2::new(-0.5, 0.4), &DescentParameters::default());
        assert!(matches!(descent.end(), DescentEnd::LocalMinimum { step } if step < 0.01));
        assert!(descent.end_point().distance(&tip) < 0.01, "{:?}", descent.end_point());
        assert!(descent.potentials().windows(2).all(|pair| pair[1] < pair[0]));
        assert_eq!(descent.path().len(), descent.potentials().len());
    }

    #[test]
    fn a_short_budget_ends_at_the_iteration_limit() {
        let parameters = DescentParameters { max_iterations: 3, ..DescentParameters::default() };
        let descent = descend(|point| point.x, Point2::new(0.0, 0.0), &parameters);
        assert_eq!(descent.end(), DescentEnd::IterationLimit);
        assert_eq!(descent.path().len(), 4);
    }

    #[test]
    fn a_flat_or_undefined_potential_stays_where_it_starts() {
        for flat in [0.0, f64::NAN] {
            let descent = descend(|_| flat, Point2::new(1.0, 1.0), &DescentParameters::default());
            assert_eq!(descent.path(), [Point2::new(1.0, 1.0)]);
            assert!(matches!(descent.end(), DescentEnd::LocalMinimum { .. }));
        }
    }

    #[test]
    fn refuses_what_cannot_descend() {
        let valid = DescentParameters::default();
        assert!(valid.validate("descent").is_ok());
        for (invalid, field) in [
            (DescentParameters { step: 0.0, ..valid }, "descent.step"),
            (DescentParameters { smallest_step: 0.1, ..valid }, "descent.smallest_step"),
            (DescentParameters { shrink: 1.0, ..valid }, "descent.shrink"),
            (DescentParameters { directions: 2, ..valid }, "descent.directions"),
            (DescentParameters { max_iterations: 0, ..valid }, "descent.max_iterations"),
        ] {
            assert_eq!(invalid.validate("descent").unwrap_err().field, field);
        }
    }
}
