//! The curves on which the ground's surface can change, folded onto the quarter `x, y >= 0` (the
//! carpet, its paint and the goals are symmetric about both axes): lines of constant x (the axis,
//! the halfway line's edge, the penalty lines' edges, the end walls, the goals' backs), lines of
//! constant y (the axis, the edges of the penalty areas' side lines, the side walls, the goals'
//! sides), the corner cuts' diagonal and the centre circle's two edges. A straight path on the
//! ground that meets none of them stays on one surface.

use cmpack_field::Field;
use cmpack_geometry::Vector2;
use cmpack_geometry::frames::Field as FieldFrame;

/// The borders of one field's ground.
#[derive(Debug, Clone, PartialEq)]
pub struct GroundBorders {
    xs: [f64; 6],
    ys: [f64; 5],
    /// The corner cuts lie on `x + y = diagonal`.
    diagonal: f64,
    radii: [f64; 2],
}

impl GroundBorders {
    /// The borders of `field`'s ground.
    pub fn new(field: &Field) -> Self {
        let half = field.lines.width / 2.0;
        let (half_length, half_width) = (field.half_length(), field.half_width());
        let penalty_line_x = half_length - field.lines.penalty_area_depth;
        let half_area_width = field.lines.penalty_area_width / 2.0;
        let circle_radius = field.lines.centre_circle_diameter / 2.0;
        Self {
            xs: [0.0, half, penalty_line_x - half, penalty_line_x + half, half_length, half_length + field.goals.depth],
            ys: [0.0, half_area_width - half, half_area_width + half, half_width, field.goals.width / 2.0],
            diagonal: half_length + half_width - field.carpet.corner_cut,
            radii: [circle_radius - half, circle_radius + half],
        }
    }

    /// How far from field-frame ground point `(x, y)` along the unit `direction` the first border
    /// (or axis, where the quarter folds) is, metres: zero on one, infinite when the path meets none.
    pub fn distance_along(&self, x: f64, y: f64, direction: Vector2<FieldFrame>) -> f64 {
        let (px, py) = (x.abs(), y.abs());
        let vx = if x < 0.0 { -direction.x } else { direction.x };
        let vy = if y < 0.0 { -direction.y } else { direction.y };
        let lines = first_line_ahead(px, vx, &self.xs).min(first_line_ahead(py, vy, &self.ys));
        let diagonal = first_line_ahead(px + py, vx + vy, &[self.diagonal]);
        let circles = self.radii.map(|radius| first_circle_crossing(px, py, vx, vy, radius));
        lines.min(diagonal).min(circles[0]).min(circles[1])
    }
}

/// The least `t >= 0` at which `position + t * velocity` reaches one of `lines`; infinite when it
/// reaches none.
fn first_line_ahead(position: f64, velocity: f64, lines: &[f64]) -> f64 {
    if velocity == 0.0 {
        return f64::INFINITY;
    }
    let mut nearest = f64::INFINITY;
    for line in lines {
        let gap = (line - position) * velocity.signum();
        if gap >= 0.0 && gap < nearest {
            nearest = gap;
        }
    }
    nearest / velocity.abs()
}

/// The least `t >= 0` at which `(px, py) + t * (vx, vy)` (a unit velocity) is `radius` from the
/// origin; infinite when it never is.
fn first_circle_crossing(px: f64, py: f64, vx: f64, vy: f64, radius: f64) -> f64 {
    let along = px * vx + py * vy;
    let discriminant = along * along - (px * px + py * py - radius * radius);
    if discriminant < 0.0 {
        return f64::INFINITY;
    }
    let root = discriminant.sqrt();
    let (first, second) = (-along - root, -along + root);
    if first >= 0.0 {
        first
    } else if second >= 0.0 {
        second
    } else {
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::shapes::Ground;

    #[test]
    fn paths_end_at_the_first_border_ahead() {
        let borders = GroundBorders::new(&Field::default());
        let along = |x, y, dx: f64, dy: f64| borders.distance_along(x, y, Vector2::new(dx, dy).normalize());
        // Towards the halfway line's edge at 0.0125, from either side of the field.
        assert!((along(0.5, 1.0, -1.0, 0.0) - 0.4875).abs() < 1e-12);
        assert!((along(-0.5, 1.0, 1.0, 0.0) - 0.4875).abs() < 1e-12);
        // Out from near the centre spot to the circle's inner edge, 0.1375 from the spot.
        assert!((along(0.03, 0.04, 0.6, 0.8) - 0.0875).abs() < 1e-12);
        // Along the side wall to the edge of the penalty line, then to the corner cut's diagonal.
        assert!((along(1.0, -1.45, 1.0, 0.0) - 0.6875).abs() < 1e-12);
        assert!((along(2.0, -1.0, 1.0, 0.0) - 0.15).abs() < 1e-12);
        // On a border (the axis too), or with nothing ahead.
        assert_eq!(along(0.0125, 0.7, 1.0, 0.0), 0.0);
        assert_eq!(along(0.0, 0.5, 1.0, 0.0), 0.0);
        assert_eq!(along(2.7, 1.0, 1.0, 0.0), f64::INFINITY);
    }

    #[test]
    fn every_point_short_of_the_first_border_shows_the_starting_surface() {
        let field = Field::default();
        let (borders, ground) = (GroundBorders::new(&field), Ground::new(&field));
        let mut checked = 0;
        for index in 0..2000 {
            // A spread of starts over the field and around it, and of headings.
            let t = f64::from(index);
            let (x, y) = (2.8 * (t * 0.7548).sin(), 1.8 * (t * 0.5698).cos());
            let heading = t * 2.3999;
            let direction = Vector2::new(heading.cos(), heading.sin());
            let distance = borders.distance_along(x, y, direction).min(3.0);
            let start = ground.surface_at(x, y);
            for step in 1..100 {
                let s = distance * f64::from(step) / 100.0 * 0.999;
                assert_eq!(ground.surface_at(x + s * direction.x, y + s * direction.y), start, "({x}, {y}) {heading}");
                checked += 1;
            }
        }
        assert!(checked > 100_000);
    }
}
