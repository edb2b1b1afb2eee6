//! The ground plane `z = 0`: carpet with its painted lines inside the walls (and on the goals' floors),
//! the floor of the room outside; and how far along a path on it the surface is sure to stay.

use cmpack_field::Field;
use cmpack_geometry::Vector2;
use cmpack_geometry::frames::Field as FieldFrame;

use super::ground_borders::GroundBorders;
use crate::render::{ObjectId, Surface, fixed_ids};

/// What is painted where on the ground, from the field's numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct Ground {
    field: Field,
    half_line_width: f64,
    centre_circle_radius: f64,
    /// How far from the centre spot, along x and along y, the centre circle's paint reaches.
    circle_reach: f64,
    penalty_line_x: f64,
    half_area_width: f64,
    borders: GroundBorders,
}

impl Ground {
    /// The ground of `field`.
    pub fn new(field: &Field) -> Self {
        let half_line_width = field.lines.width / 2.0;
        let centre_circle_radius = field.lines.centre_circle_diameter / 2.0;
        Self {
            field: field.clone(),
            half_line_width,
            centre_circle_radius,
            circle_reach: centre_circle_radius + half_line_width,
            penalty_line_x: field.half_length() - field.lines.penalty_area_depth,
            half_area_width: field.lines.penalty_area_width / 2.0,
            borders: GroundBorders::new(field),
        }
    }

    /// On a painted line, at `(ax, ay) = (|x|, |y|)`: the cheap tests that rule out most of the
    /// carpet come first.
    fn on_line(&self, ax: f64, ay: f64) -> bool {
        let half = self.half_line_width;
        let halfway = ax <= half;
        halfway || self.on_centre_circle(ax, ay) || (ax >= self.penalty_line_x - half && self.on_penalty_area(ax, ay))
    }

    fn on_centre_circle(&self, ax: f64, ay: f64) -> bool {
        ax <= self.circle_reach
            && ay <= self.circle_reach
            && ((ax * ax + ay * ay).sqrt() - self.centre_circle_radius).abs() <= self.half_line_width
    }

    fn on_penalty_area(&self, ax: f64, ay: f64) -> bool {
        let half = self.half_line_width;
        let front = (ax - self.penalty_line_x).abs() <= half && ay <= self.half_area_width + half;
        let sides = (ay - self.half_area_width).abs() <= half && ax >= self.penalty_line_x - half;
        front || sides
    }

    /// The surface and object at field-frame ground point `(x, y)`.
    #[inline]
    pub fn surface_at(&self, x: f64, y: f64) -> (Surface, ObjectId) {
        if self.field.contains(x, y) {
            if self.on_line(x.abs(), y.abs()) {
                (Surface::Line, fixed_ids::LINES)
            } else {
                (Surface::Carpet, fixed_ids::CARPET)
            }
        } else if self.field.goal_containing(x, y).is_some() {
            (Surface::Carpet, fixed_ids::CARPET)
        } else {
            (Surface::OuterFloor, fixed_ids::OUTER_FLOOR)
        }
    }

    /// How far from field-frame ground point `(x, y)` along the unit `direction` the ground is sure
    /// to show what it shows at the point, metres (see [`GroundBorders::distance_along`]).
    pub fn reach_along(&self, x: f64, y: f64, direction: Vector2<FieldFrame>) -> f64 {
        self.borders.distance_along(x, y, direction)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_carpet_goal_floor_and_outside_are_where_the_field_says() {
        let ground = Ground::new(&Field::default());
        assert_eq!(ground.surface_at(0.0, 1.0).0, Surface::Line);
        assert_eq!(ground.surface_at(0.15, 0.0).0, Surface::Line);
        assert_eq!(ground.surface_at(0.30, 0.05).0, Surface::Carpet);
        assert_eq!(ground.surface_at(1.70, 0.2).0, Surface::Line);
        assert_eq!(ground.surface_at(1.9, 0.5).0, Surface::Line);
        assert_eq!(ground.surface_at(-1.9, -0.5).0, Surface::Line);
        assert_eq!(ground.surface_at(1.9, 0.6).0, Surface::Carpet);
        assert_eq!(ground.surface_at(2.4, 0.1).0, Surface::Carpet);
        assert_eq!(ground.surface_at(2.4, 0.4).0, Surface::OuterFloor);
        assert_eq!(ground.surface_at(2.1, 1.4).0, Surface::OuterFloor);
    }
}
