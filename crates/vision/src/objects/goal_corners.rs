//! The goal's corner search of the CMPack'02 report. Through the goal region's centroid a line along
//! the robot-frame -z direction (as the image shows it) runs to points a (top) and b (bottom); from
//! the point midway between the centroid and a, a line along robot-frame y runs to points c (left)
//! and d (right). These give a rectangle's four approximate corners; from each, a search along the
//! 45-degree diagonal (inwards if off the goal colour, outwards while on it) reaches the goal colour,
//! and a one-pixel gradient ascent on the dot product with the outward 45-degree vector, trying the
//! neighbours in order of increasing angle to it and staying on the goal colour, finds the corner.

use cmpack_geometry::frames::Image;
use cmpack_geometry::{Point2, Vector2};

use crate::low_level::region::Region;
use crate::low_level::segmenter::Segmentation;
use crate::objects::view_geometry::color_at;

/// The goal's four corners (pixel centres) and the scan points they came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoalCorners {
    /// The top end of the line along -z through the centroid.
    pub a: Point2<Image>,
    /// Its bottom end.
    pub b: Point2<Image>,
    /// The left end of the line along y through the point midway between the centroid and a.
    pub c: Point2<Image>,
    /// Its right end.
    pub d: Point2<Image>,
    /// Corners, in the order top left, top right, bottom left, bottom right.
    pub corners: [Point2<Image>; 4],
}

/// Index of the top-left corner in [`GoalCorners::corners`].
pub const TOP_LEFT: usize = 0;
/// Index of the top-right corner.
pub const TOP_RIGHT: usize = 1;
/// Index of the bottom-left corner.
pub const BOTTOM_LEFT: usize = 2;
/// Index of the bottom-right corner.
pub const BOTTOM_RIGHT: usize = 3;

/// The searches' limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerSearchLimits {
    /// Pixels of another colour a scan line steps over before it ends.
    pub scan_gap: u32,
    /// Steps the 45-degree search takes at most.
    pub diagonal_steps: u32,
}

/// The unit image direction of robot-frame -y (rightwards in the image) for `down`, the image direction of -z.
pub fn image_right_of(down: &Vector2<Image>) -> Vector2<Image> {
    Vector2::new(down.y, -down.x)
}

/// The pixel under continuous image point `point`.
fn pixel_of(point: &Point2<Image>) -> (i64, i64) {
    (point.x.floor() as i64, point.y.floor() as i64)
}

fn pixel_centre(x: i64, y: i64) -> Point2<Image> {
    Point2::new(x as f64 + 0.5, y as f64 + 0.5)
}

fn is_color(segmentation: &Segmentation, color: u8, x: i64, y: i64) -> bool {
    color_at(segmentation, x, y) == Some(color)
}

/// From `start`, steps one pixel at a time along unit `direction` and returns the centre of the last
/// pixel of `color` before more than `gap` pixels of other colours (or the image edge); `start` if none.
pub fn scan_to_end(
    segmentation: &Segmentation,
    color: u8,
    start: &Point2<Image>,
    direction: &Vector2<Image>,
    gap: u32,
) -> Point2<Image> {
    let (start_x, start_y) = pixel_of(start);
    let mut last = pixel_centre(start_x, start_y);
    let mut misses = 0;
    let longest = (segmentation.width() + segmentation.height()) as u32;
    for step in 1..=longest {
        let point = *start + *direction * f64::from(step);
        let (x, y) = pixel_of(&point);
        match color_at(segmentation, x, y) {
            None => break,
            Some(found) if found == color => {
                last = pixel_centre(x, y);
                misses = 0;
            }
            Some(_) => {
                misses += 1;
                if misses > gap {
                    break;
                }
            }
        }
    }
    last
}

/// The gradient ascent: from pixel (`x`, `y`) of `color`, moves to the first neighbour of `color`, in
/// order of increasing angle to `outward`, that raises the dot product with `outward`, until none does.
pub fn ascend_to_corner(
    segmentation: &Segmentation,
    color: u8,
    (mut x, mut y): (i64, i64),
    outward: &Vector2<Image>,
) -> (i64, i64) {
    let mut neighbours = [(-1, -1), (0, -1), (1, -1), (-1, 0), (1, 0), (-1, 1), (0, 1), (1, 1)].map(|(dx, dy)| {
        let offset = Vector2::new(dx as f64, dy as f64);
        (dx, dy, offset.angle_between(outward), offset.dot(outward) > 1e-9)
    });
    neighbours.sort_by(|a, b| a.2.total_cmp(&b.2));
    let most_steps = segmentation.width() * segmentation.height();
    for _ in 0..most_steps {
        let raises =
            |&&(dx, dy, _, ascends): &&(i64, i64, f64, bool)| ascends && is_color(segmentation, color, x + dx, y + dy);
        let Some(&(dx, dy, _, _)) = neighbours.iter().find(raises) else {
            break;
        };
        x += dx;
        y += dy;
    }
    (x, y)
}

/// From `approximate`, the 45-degree search along `outward`: inwards until the goal colour if off it,
/// outwards while on it; then the gradient ascent. `None` if no goal colour is met within the step limit.
pub fn search_corner(
    segmentation: &Segmentation,
    color: u8,
    approximate: &Point2<Image>,
    outward: &Vector2<Image>,
    limits: &CornerSearchLimits,
) -> Option<Point2<Image>> {
    let (mut x, mut y) = pixel_of(approximate);
    let (step_x, step_y) = (outward.x.signum() as i64, outward.y.signum() as i64);
    if is_color(segmentation, color, x, y) {
        for _ in 0..limits.diagonal_steps {
            if !is_color(segmentation, color, x + step_x, y + step_y) {
                break;
            }
            x += step_x;
            y += step_y;
        }
    } else {
        let mut steps = 0;
        while !is_color(segmentation, color, x, y) {
            steps += 1;
            if steps > limits.diagonal_steps {
                return None;
            }
            x -= step_x;
            y -= step_y;
        }
    }
    let (x, y) = ascend_to_corner(segmentation, color, (x, y), outward);
    Some(pixel_centre(x, y))
}

/// The corner search over a goal `region`, with `down` the unit image direction of robot-frame -z at its centroid.
pub fn find_goal_corners(
    segmentation: &Segmentation,
    region: &Region,
    down: &Vector2<Image>,
    limits: &CornerSearchLimits,
) -> Option<GoalCorners> {
    let color = region.color;
    let (cx, cy) = region.centroid();
    let centroid = Point2::new(cx, cy);
    let right = image_right_of(down);
    let a = scan_to_end(segmentation, color, &centroid, &-*down, limits.scan_gap);
    let b = scan_to_end(segmentation, color, &centroid, down, limits.scan_gap);
    let midway = Point2::new((centroid.x + a.x) / 2.0, (centroid.y + a.y) / 2.0);
    let c = scan_to_end(segmentation, color, &midway, &-right, limits.scan_gap);
    let d = scan_to_end(segmentation, color, &midway, &right, limits.scan_gap);
    let along = |point: &Point2<Image>, axis: &Vector2<Image>| (*point - centroid).dot(axis);
    let (top, bottom) = (along(&a, down), along(&b, down));
    let (left, right_end) = (along(&c, &right), along(&d, &right));
    let corner_at = |side: f64, height: f64| centroid + right * side + *down * height;
    let diagonal = |side: f64, height: f64| (right * side + *down * height) / std::f64::consts::SQRT_2;
    let approximations = [
        (corner_at(left, top), diagonal(-1.0, -1.0)),
        (corner_at(right_end, top), diagonal(1.0, -1.0)),
        (corner_at(left, bottom), diagonal(-1.0, 1.0)),
        (corner_at(right_end, bottom), diagonal(1.0, 1.0)),
    ];
    let mut corners = [Point2::origin(); 4];
    for (corner, (approximate, outward)) in corners.iter_mut().zip(approximations) {
        *corner = search_corner(segmentation, color, &approximate, &outward, limits)?;
    }
    Some(GoalCorners { a, b, c, d, corners })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::segmentation_of;
    use cmpack_field::FieldColor;

    const LIMITS: CornerSearchLimits = CornerSearchLimits { scan_gap: 1, diagonal_steps: 10 };
    const YELLOW: u8 = FieldColor::Yellow as u8;

    fn goal(rows: &[&str]) -> (Segmentation, Region) {
        let segmentation = segmentation_of(rows);
        let region = *segmentation.regions_of(YELLOW).next().unwrap();
        (segmentation, region)
    }

    #[test]
    fn an_upright_rectangle_has_its_own_corners() {
        let (segmentation, region) =
            goal(&["............", "..yyyyyyyy..", "..yyyyyyyy..", "..yyyyyyyy..", "..yyyyyyyy..", "gggggggggggg"]);
        let found = find_goal_corners(&segmentation, &region, &Vector2::new(0.0, 1.0), &LIMITS).unwrap();
        let centres = found.corners.map(|p| (p.x - 0.5, p.y - 0.5));
        assert_eq!(centres, [(2.0, 1.0), (9.0, 1.0), (2.0, 4.0), (9.0, 4.0)]);
        assert_eq!((found.a.y - 0.5, found.b.y - 0.5), (1.0, 4.0));
    }

    #[test]
    fn a_leaning_quadrilateral_is_climbed_to_its_true_corners_past_a_notch() {
        let (segmentation, region) = goal(&[
            "..............",
            ".....yyyyyy...",
            "....yyyyyyyy..",
            "...yyyyyyyyyy.",
            "...yyyyyyyyyy.",
            "..yyyyyyy.yyy.",
            "..yyyyyyyyyyy.",
            "..............",
        ]);
        let found = find_goal_corners(&segmentation, &region, &Vector2::new(0.0, 1.0), &LIMITS).unwrap();
        let centres = found.corners.map(|p| (p.x - 0.5, p.y - 0.5));
        assert_eq!(centres[TOP_LEFT], (5.0, 1.0));
        assert_eq!(centres[TOP_RIGHT], (10.0, 1.0));
        assert_eq!(centres[BOTTOM_LEFT], (2.0, 6.0));
        assert_eq!(centres[BOTTOM_RIGHT], (12.0, 6.0));
    }

    #[test]
    fn the_ascent_tries_the_straight_diagonal_first_and_stays_on_the_colour() {
        let segmentation = segmentation_of(&["y....", ".y...", "..y..", "..yy.", "....."]);
        let outward = Vector2::new(-1.0, -1.0) / std::f64::consts::SQRT_2;
        assert_eq!(ascend_to_corner(&segmentation, YELLOW, (3, 3), &outward), (0, 0));
        let inward = Vector2::new(1.0, 1.0) / std::f64::consts::SQRT_2;
        assert_eq!(ascend_to_corner(&segmentation, YELLOW, (0, 0), &inward), (3, 3));
    }

    #[test]
    fn a_corner_search_that_meets_no_goal_colour_gives_up() {
        let segmentation = segmentation_of(&["y.....", "......", "......"]);
        let outward = Vector2::new(1.0, 1.0) / std::f64::consts::SQRT_2;
        let limits = CornerSearchLimits { scan_gap: 0, diagonal_steps: 1 };
        assert!(search_corner(&segmentation, YELLOW, &Point2::new(4.5, 2.5), &outward, &limits).is_none());
        let found = search_corner(&segmentation, YELLOW, &Point2::new(2.5, 2.5), &outward, &LIMITS).unwrap();
        assert_eq!(found, Point2::new(0.5, 0.5));
    }
}
