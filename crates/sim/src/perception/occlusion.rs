//! Robots' bodies hiding what is behind them: a line of sight from a lens to a point is blocked when
//! it passes through a part of a robot, each robot's parts being the boxes the renderer draws.

use cmpack_geometry::frames::{Field, Robot};
use cmpack_geometry::{Isometry2, Isometry3, Point2, Point3};

use crate::render::RobotAppearance;
use crate::render::shapes::slab_entry;

/// One box of a robot's body, in that robot's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Part {
    centre: Point3<Robot>,
    half_size: nalgebra::Vector3<f64>,
}

impl Part {
    /// Whether the line from `from` to `to` enters the box short of `to`.
    fn blocks(&self, from: &Point3<Robot>, direction: &nalgebra::Vector3<f64>) -> bool {
        slab_entry(&(*from - self.centre).inner, direction, &self.half_size, 1.0).is_some()
    }
}

/// The shape of a robot's body as an obstacle, in its own frame.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyShape {
    parts: Vec<Part>,
    /// The box round all the parts.
    whole: Part,
    /// No part reaches farther from the robot-frame origin on the ground than this, metres.
    reach: f64,
}

impl BodyShape {
    /// The body the renderer draws as `appearance`.
    pub fn new(appearance: &RobotAppearance) -> Self {
        let parts: Vec<Part> = appearance
            .parts()
            .into_iter()
            .map(|part| Part { centre: part.centre, half_size: nalgebra::Vector3::from(part.size) / 2.0 })
            .collect();
        let low = parts.iter().fold(nalgebra::Vector3::repeat(f64::INFINITY), |low, part| {
            low.inf(&(part.centre.inner.coords - part.half_size))
        });
        let high = parts.iter().fold(nalgebra::Vector3::repeat(f64::NEG_INFINITY), |high, part| {
            high.sup(&(part.centre.inner.coords + part.half_size))
        });
        let middle = (low + high) / 2.0;
        let whole = Part { centre: Point3::new(middle.x, middle.y, middle.z), half_size: (high - low) / 2.0 };
        let reach = parts
            .iter()
            .map(|part| (part.centre.x.abs() + part.half_size.x).hypot(part.centre.y.abs() + part.half_size.y))
            .fold(0.0, f64::max);
        Self { parts, whole, reach }
    }

    /// Whether the straight line from `from` to `to` (both in this robot's frame) passes through
    /// one of its parts, short of `to`.
    pub fn blocks(&self, from: &Point3<Robot>, to: &Point3<Robot>) -> bool {
        let direction = (*to - *from).inner;
        self.whole.blocks(from, &direction) && self.parts.iter().any(|part| part.blocks(from, &direction))
    }
}

/// The ground distance from `point` to the segment from `start` to `end`.
fn distance_to_segment<F>(point: &Point2<F>, start: &Point2<F>, end: &Point2<F>) -> f64 {
    let along = *end - *start;
    let length_squared = along.dot(&along);
    let share =
        if length_squared > 0.0 { ((*point - *start).dot(&along) / length_squared).clamp(0.0, 1.0) } else { 0.0 };
    (*start + along * share).distance(point)
}

/// The robots standing on the field, as obstacles to lines of sight.
#[derive(Debug, Clone)]
pub struct RobotBodies<'a> {
    shape: &'a BodyShape,
    robots: Vec<Isometry3<Robot, Field>>,
}

impl<'a> RobotBodies<'a> {
    /// Robots of body `shape` standing at `robots`.
    pub fn new(shape: &'a BodyShape, robots: &[Isometry2<Robot, Field>]) -> Self {
        Self { shape, robots: robots.iter().map(Isometry2::to_3d).collect() }
    }

    /// Each robot's frame in the field frame, in the order given.
    pub fn robots(&self) -> &[Isometry3<Robot, Field>] {
        &self.robots
    }

    /// Whether a robot other than robot `except` (an index into the robots given) stands between
    /// `from` and `to`. Robots farther from the line on the ground than any of their parts reaches
    /// are passed over before the line is put in their frames.
    pub fn hide(&self, from: &Point3<Field>, to: &Point3<Field>, except: Option<usize>) -> bool {
        let (from_on_ground, to_on_ground) = (from.xy(), to.xy());
        self.robots
            .iter()
            .enumerate()
            .filter(|(index, robot_to_field)| {
                Some(*index) != except
                    && distance_to_segment(&robot_to_field.origin().xy(), &from_on_ground, &to_on_ground)
                        <= self.shape.reach
            })
            .any(|(_, robot_to_field)| {
                self.shape.blocks(&robot_to_field.inverse_transform(*from), &robot_to_field.inverse_transform(*to))
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_robot_between_hides_and_one_beside_or_below_the_line_does_not() {
        let shape = BodyShape::new(&RobotAppearance::default());
        let lens = Point3::<Field>::new(0.0, 0.0, 0.2);
        let ball = Point3::new(1.0, 0.0, 0.0425);
        let between = [Isometry2::new(0.5, 0.0, 1.0)];
        assert!(RobotBodies::new(&shape, &between).hide(&lens, &ball, None));
        assert!(!RobotBodies::new(&shape, &between).hide(&lens, &ball, Some(0)), "a robot does not hide itself");
        let beside = [Isometry2::new(0.5, 0.3, 1.0)];
        assert!(!RobotBodies::new(&shape, &beside).hide(&lens, &ball, None));
        let behind = [Isometry2::new(1.5, 0.0, 0.0)];
        assert!(!RobotBodies::new(&shape, &behind).hide(&lens, &ball, None), "a robot beyond the ball");
        let high_lens = Point3::new(0.0, 0.0, 2.0);
        let near_ball = [Isometry2::new(0.3, 0.0, 0.0)];
        assert!(!RobotBodies::new(&shape, &near_ball).hide(&high_lens, &ball, None), "seen from above");
    }

    #[test]
    fn the_box_round_the_body_holds_every_part_and_no_more() {
        let shape = BodyShape::new(&RobotAppearance::default());
        let appearance = RobotAppearance::default();
        let low = shape.whole.centre.inner - shape.whole.half_size;
        let high = shape.whole.centre.inner + shape.whole.half_size;
        let rear = -appearance.neck_ahead_of_body_centre - appearance.body_size[0] / 2.0;
        let head_top =
            appearance.body_centre_height + appearance.head_centre_above_neck + appearance.head_size[2] / 2.0;
        assert!((low.x - rear).abs() < 1e-12 && low.z.abs() < 1e-12 && (high.z - head_top).abs() < 1e-12);
        assert!(
            (high.y - (appearance.leg_y + appearance.leg_thickness / 2.0)).abs() < 1e-12
                && (low.y + high.y).abs() < 1e-12
        );
    }

    #[test]
    fn the_ground_distance_to_a_segment_is_to_its_nearest_point() {
        let (start, end) = (Point2::<Field>::new(1.0, 1.0), Point2::new(3.0, 1.0));
        assert!((distance_to_segment(&Point2::origin(), &start, &end) - 2f64.sqrt()).abs() < 1e-12);
        assert!((distance_to_segment(&Point2::new(2.0, 0.0), &start, &end) - 1.0).abs() < 1e-12);
        assert!((distance_to_segment(&Point2::new(2.0, 0.0), &start, &start) - 2f64.sqrt()).abs() < 1e-12);
    }
}
