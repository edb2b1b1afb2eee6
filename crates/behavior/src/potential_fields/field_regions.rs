//! The places a supporter must keep away from, as signed distances: the carpet's walls (with the cut
//! corners) and its own team's defence zone, where only the goalie may be (report 4.3, Eq. 2).

use cmpack_field::Field;
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;

/// The carpet inside the walls: a rectangle with its four corners cut by 45-degree walls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarpetOutline {
    /// Half the inside length, metres.
    pub half_length: f64,
    /// Half the inside width, metres.
    pub half_width: f64,
    /// Leg length of each corner's cut triangle, metres.
    pub corner_cut: f64,
}

impl CarpetOutline {
    /// The outline of `field`'s carpet.
    pub fn of(field: &Field) -> Self {
        Self { half_length: field.half_length(), half_width: field.half_width(), corner_cut: field.carpet.corner_cut }
    }

    /// How far `point` is inside the nearest wall, metres: positive on the carpet, negative beyond
    /// a wall (there, how far beyond the farthest-crossed wall line).
    pub fn distance_inside(&self, point: Point2<FieldFrame>) -> f64 {
        let (x, y) = (point.x.abs(), point.y.abs());
        let corner = (self.half_length + self.half_width - self.corner_cut - x - y) / std::f64::consts::SQRT_2;
        (self.half_length - x).min(self.half_width - y).min(corner)
    }
}

/// The defended goal's penalty area: a box from the own goal line out into the field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefenceZone {
    /// Centre of the box, field frame.
    pub centre: Point2<FieldFrame>,
    /// Half its size along x, metres.
    pub half_depth: f64,
    /// Half its size along y, metres.
    pub half_width: f64,
}

impl DefenceZone {
    /// The penalty area in front of `field`'s defended goal (at -x).
    pub fn of(field: &Field) -> Self {
        let half_depth = field.lines.penalty_area_depth / 2.0;
        Self {
            centre: Point2::new(-field.half_length() + half_depth, 0.0),
            half_depth,
            half_width: field.lines.penalty_area_width / 2.0,
        }
    }

    /// How far `point` is outside the box, metres: the distance to it outside, minus the
    /// distance to its nearest side inside.
    pub fn distance_outside(&self, point: Point2<FieldFrame>) -> f64 {
        let beyond_x = (point.x - self.centre.x).abs() - self.half_depth;
        let beyond_y = (point.y - self.centre.y).abs() - self.half_width;
        let outside = beyond_x.max(0.0).hypot(beyond_y.max(0.0));
        outside + beyond_x.max(beyond_y).min(0.0)
    }

    /// A point at least `margin` outside the box: `point` itself when it is; a point inside the
    /// box or in front of it moved straight out of the front (towards the field, not along the
    /// goal line); a point beside the box moved farther out sideways.
    pub fn keep_out(&self, point: Point2<FieldFrame>, margin: f64) -> Point2<FieldFrame> {
        if self.distance_outside(point) >= margin {
            return point;
        }
        let offset_y = point.y - self.centre.y;
        if offset_y.abs() <= self.half_width {
            return Point2::new(self.centre.x + self.half_depth + margin, point.y);
        }
        let front = Point2::new(self.centre.x + self.half_depth + margin, point.y);
        let side = Point2::new(point.x, self.centre.y + offset_y.signum() * (self.half_width + margin));
        if point.distance(&front) <= point.distance(&side) { front } else { side }
    }

    /// The point nearest `point` that lies at least `margin` inside the box (its centre line when
    /// the box is narrower than twice the margin).
    pub fn keep_in(&self, point: Point2<FieldFrame>, margin: f64) -> Point2<FieldFrame> {
        let clamp = |value: f64, centre: f64, half: f64| {
            let half = (half - margin).max(0.0);
            value.clamp(centre - half, centre + half)
        };
        Point2::new(clamp(point.x, self.centre.x, self.half_depth), clamp(point.y, self.centre.y, self.half_width))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_carpet_distance_is_to_the_nearest_wall_and_negative_beyond() {
        let outline = CarpetOutline::of(&Field::default());
        assert!((outline.distance_inside(Point2::new(0.0, 0.0)) - 1.45).abs() < 1e-12);
        assert!((outline.distance_inside(Point2::new(2.0, 0.0)) - 0.2).abs() < 1e-12);
        assert!((outline.distance_inside(Point2::new(0.5, -1.35)) - 0.1).abs() < 1e-12);
        assert!((outline.distance_inside(Point2::new(2.4, 0.0)) + 0.2).abs() < 1e-12);
        // The corner cut: the wall through (2.2, 0.95) and (1.7, 1.45).
        let on_the_cut = Point2::new(1.95, 1.2);
        assert!(outline.distance_inside(on_the_cut).abs() < 1e-12);
        assert!((outline.distance_inside(Point2::new(1.85, 1.1)) - 0.1 * std::f64::consts::SQRT_2).abs() < 1e-12);
    }

    #[test]
    fn the_zone_distance_is_euclidean_outside_and_negative_inside() {
        let zone = DefenceZone::of(&Field::default());
        assert!((zone.distance_outside(Point2::new(-1.2, 0.0)) - 0.5).abs() < 1e-12);
        assert!((zone.distance_outside(Point2::new(-1.4, 0.9)) - 0.5).abs() < 1e-12);
        assert!((zone.distance_outside(Point2::new(-1.8, 0.0)) + 0.1).abs() < 1e-12);
        assert!(zone.distance_outside(Point2::new(-1.7, 0.2)).abs() < 1e-12);
    }

    #[test]
    fn a_point_is_kept_out_of_the_zone_by_the_nearer_way_and_kept_in_it_by_clamping() {
        let zone = DefenceZone::of(&Field::default());
        let near = |a: Point2<FieldFrame>, b: Point2<FieldFrame>| a.distance(&b) < 1e-12;
        assert!(near(zone.keep_out(Point2::new(-1.8, 0.1), 0.1), Point2::new(-1.6, 0.1)), "out of the front");
        assert!(
            near(zone.keep_out(Point2::new(-2.1, -0.45), 0.1), Point2::new(-1.6, -0.45)),
            "inside: out of the front"
        );
        assert!(near(zone.keep_out(Point2::new(-2.1, -0.55), 0.1), Point2::new(-2.1, -0.6)), "beside: sideways");
        assert!(near(zone.keep_out(Point2::new(0.0, 0.0), 0.1), Point2::new(0.0, 0.0)), "already out");
        assert!(near(zone.keep_in(Point2::new(0.0, 1.0), 0.05), Point2::new(-1.75, 0.45)));
        assert!(near(zone.keep_in(Point2::new(-2.0, 0.2), 0.05), Point2::new(-2.0, 0.2)));
    }
}
