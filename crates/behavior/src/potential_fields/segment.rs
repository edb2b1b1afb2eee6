//! The distance from a point to a line segment, which the ball corridor (Eq. 7) and the block goal
//! term (Eq. 8) measure.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;

/// The distance from `point` to the segment from `start` to `end` (a point when they coincide), metres.
pub fn distance_to_segment(point: Point2<FieldFrame>, start: Point2<FieldFrame>, end: Point2<FieldFrame>) -> f64 {
    let along = end - start;
    let length_squared = along.dot(&along);
    let fraction =
        if length_squared > 0.0 { ((point - start).dot(&along) / length_squared).clamp(0.0, 1.0) } else { 0.0 };
    point.distance(&(start + along * fraction))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn measures_to_the_nearest_point_of_the_segment() {
        let (start, end) = (Point2::new(0.0, 0.0), Point2::new(2.0, 0.0));
        assert!((distance_to_segment(Point2::new(1.0, 0.5), start, end) - 0.5).abs() < 1e-12);
        assert!((distance_to_segment(Point2::new(-0.3, 0.4), start, end) - 0.5).abs() < 1e-12);
        assert!((distance_to_segment(Point2::new(2.3, -0.4), start, end) - 0.5).abs() < 1e-12);
        assert!((distance_to_segment(Point2::new(3.0, 4.0), start, start) - 5.0).abs() < 1e-12);
    }
}
