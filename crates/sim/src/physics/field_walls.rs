//! The walls a ball and robots bounce off: the carpet's edge with its cut corners, broken at each
//! goal's mouth by the goal's open box (side walls and back), as one closed outline.

use cmpack_field::Field;
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;

/// The walls' outline, counter-clockwise from the attacked goal's left post, closed (the first
/// point again at the end), field frame, metres.
pub fn wall_outline(field: &Field) -> Vec<Point2<FieldFrame>> {
    let (length, width, cut) = (field.half_length(), field.half_width(), field.carpet.corner_cut);
    let (post, back) = (field.goals.width / 2.0, field.half_length() + field.goals.depth);
    let points = [
        (length, post),
        (length, width - cut),
        (length - cut, width),
        (-length + cut, width),
        (-length, width - cut),
        (-length, post),
        (-back, post),
        (-back, -post),
        (-length, -post),
        (-length, -width + cut),
        (-length + cut, -width),
        (length - cut, -width),
        (length, -width + cut),
        (length, -post),
        (back, -post),
        (back, post),
        (length, post),
    ];
    points.into_iter().map(|(x, y)| Point2::new(x, y)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_outline_closes_round_the_carpet_and_both_goal_boxes() {
        let field = Field::default();
        let outline = wall_outline(&field);
        assert_eq!(outline.first(), outline.last());
        let area: f64 = outline.windows(2).map(|pair| pair[0].x * pair[1].y - pair[1].x * pair[0].y).sum::<f64>() / 2.0;
        let carpet = 4.4 * 2.9 - 4.0 * 0.5 * 0.5 * 0.5;
        let goals = 2.0 * 0.3 * 0.6;
        assert!((area - (carpet + goals)).abs() < 1e-9, "{area}");
        for point in &outline {
            assert!(
                field.contains(point.x, point.y)
                    || field.goal_containing(point.x * 0.999, point.y * 0.999).is_some()
                    || point.x.abs() > 2.2
            );
        }
    }
}
