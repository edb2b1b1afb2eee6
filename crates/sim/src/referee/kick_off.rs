//! Where the referee places the robots: for a kick-off (the kicking team's striker at the centre
//! circle, the others spread behind, the goalie on its goal line), and back from a penalty (on the
//! halfway line at a side wall, facing into the field).

use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2};

use crate::referee::TeamSide;

/// The kick-off place of `player` (1 is the goalie) of `side`, home field frame; `kicking_off` for
/// the team that kicks off.
pub fn kick_off_pose(field: &Field, side: TeamSide, player: u8, kicking_off: bool) -> Isometry2<Robot, FieldFrame> {
    let goal_line = field.half_length() - 0.15;
    let circle = field.lines.centre_circle_diameter / 2.0;
    let (x, y) = match (player, kicking_off) {
        (1, _) => (-goal_line, 0.0),
        (2, true) => (-(circle + 0.1), 0.0),
        (2, false) => (-(circle + 0.45), 0.0),
        (3, true) => (-0.8, 0.6),
        (3, false) => (-1.1, 0.6),
        (_, true) => (-0.8, -0.6),
        (_, false) => (-1.1, -0.6),
    };
    let sign = side.attack_sign();
    let heading = if sign > 0.0 { 0.0 } else { std::f64::consts::PI };
    Isometry2::new(sign * x, sign * y, heading)
}

/// Where a robot comes back from a penalty: on the halfway line next to the side wall farther
/// from the ball, facing into the field.
pub fn return_pose(field: &Field, ball: Point2<FieldFrame>) -> Isometry2<Robot, FieldFrame> {
    let y = field.half_width() - 0.15;
    if ball.y > 0.0 {
        Isometry2::new(0.0, -y, std::f64::consts::FRAC_PI_2)
    } else {
        Isometry2::new(0.0, y, -std::f64::consts::FRAC_PI_2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_team_lines_up_in_its_own_half_facing_the_other_and_the_kicker_stays_out_of_the_circle() {
        let field = Field::default();
        for side in TeamSide::BOTH {
            for kicking_off in [true, false] {
                let mut places = Vec::new();
                for player in 1..=4 {
                    let pose = kick_off_pose(&field, side, player, kicking_off);
                    assert!(field.contains(pose.x(), pose.y()));
                    assert!(pose.x() * side.attack_sign() < 0.0, "{side:?} {player} in its own half");
                    assert!(pose.origin().coords().norm() > field.lines.centre_circle_diameter / 2.0);
                    assert!((pose.theta().cos() - side.attack_sign()).abs() < 1e-12, "facing the other goal");
                    places.push(pose.origin());
                }
                for (index, place) in places.iter().enumerate() {
                    assert!(places[index + 1..].iter().all(|other| other.distance(place) > 0.3));
                }
            }
        }
        let back = return_pose(&field, Point2::new(0.5, 1.0));
        assert!(back.y() < 0.0 && back.x() == 0.0 && field.contains(back.x(), back.y()));
    }
}
