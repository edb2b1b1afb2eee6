//! The ball and the other robots a camera has in view, and where they truly are from the robot: the
//! ball when its centre is in sight, a robot when the middle of its uniform band is (another robot's
//! body in the way hides it). Both the modelled perception and the fit of its noise use it.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field;

use crate::perception::Sight;
use crate::render::RobotAppearance;

/// Where a ball or robot in view truly is: the ground range and bearing of its reference point (the
/// ball's centre, a robot's pose point) from the viewing robot-frame origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectInView {
    /// Ground distance, metres.
    pub range: f64,
    /// Bearing from the viewing robot's heading, radians.
    pub bearing: f64,
}

impl ObjectInView {
    /// The range and bearing of `point` from the robot `sight` looks from.
    fn of(point: Point2<Field>, sight: &Sight) -> Self {
        let (range, bearing) = sight.range_and_bearing(&point);
        Self { range, bearing }
    }
}

/// A robot in view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotInView {
    /// Which of the robots given.
    pub robot: usize,
    /// Where it is.
    pub place: ObjectInView,
}

/// The ball of `radius` lying at `ball`, if `sight` has its centre in view.
pub fn ball_in_view(ball: Point2<Field>, radius: f64, sight: &Sight) -> Option<ObjectInView> {
    sight.sees(&ball.with_z(radius), None).then(|| ObjectInView::of(ball, sight))
}

/// The robots standing in `sight`'s way (drawn as `appearance`) whose uniform band's middle it has
/// in view, each named by its place in the bodies' list.
pub fn robots_in_view(appearance: &RobotAppearance, sight: &Sight) -> Vec<RobotInView> {
    let band = appearance.uniform_centre();
    sight
        .bodies()
        .robots()
        .iter()
        .enumerate()
        .filter(|(index, robot_to_field)| sight.sees(&robot_to_field.transform(band), Some(*index)))
        .map(|(robot, robot_to_field)| RobotInView {
            robot,
            place: ObjectInView::of(robot_to_field.origin().xy(), sight),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::perception::{BodyShape, RobotBodies};
    use cmpack_aibo::{BodyPosture, CameraModel, HeadAngles, HeadGeometry};
    use cmpack_geometry::Isometry2;

    fn level_camera() -> CameraModel {
        let (head, posture) = (HeadGeometry::default(), BodyPosture::default());
        CameraModel::new(&head, &posture, &HeadAngles::new(-0.3, 0.0, 0.0, &head).unwrap())
    }

    #[test]
    fn the_ball_is_in_view_in_front_and_not_behind_beside_or_behind_a_robot() {
        let camera = level_camera();
        let shape = BodyShape::new(&RobotAppearance::default());
        let radius = 0.0425;
        let viewer = Isometry2::new(0.0, 0.0, 0.0);
        let open = Sight::new(&camera, viewer, 1.0, RobotBodies::new(&shape, &[]));
        let seen = ball_in_view(Point2::new(1.0, 0.1), radius, &open).unwrap();
        assert!((seen.range - 1.0f64.hypot(0.1)).abs() < 1e-12 && seen.bearing > 0.0);
        assert!(ball_in_view(Point2::new(-1.0, 0.0), radius, &open).is_none(), "behind the camera");
        assert!(ball_in_view(Point2::new(0.5, 1.0), radius, &open).is_none(), "beyond the image's side");
        let in_the_way = [Isometry2::new(0.5, 0.05, 0.0)];
        let blocked = Sight::new(&camera, viewer, 1.0, RobotBodies::new(&shape, &in_the_way));
        assert!(ball_in_view(Point2::new(1.0, 0.1), radius, &blocked).is_none(), "behind a robot");
    }

    #[test]
    fn a_robot_behind_another_is_hidden_and_neither_hides_itself() {
        let camera = level_camera();
        let shape = BodyShape::new(&RobotAppearance::default());
        let robots = [Isometry2::new(0.6, 0.0, 1.5), Isometry2::new(1.4, 0.0, 0.0), Isometry2::new(1.4, 0.5, 0.0)];
        let sight = Sight::new(&camera, Isometry2::new(0.0, 0.0, 0.0), 1.0, RobotBodies::new(&shape, &robots));
        let seen: Vec<usize> =
            robots_in_view(&RobotAppearance::default(), &sight).iter().map(|in_view| in_view.robot).collect();
        assert_eq!(seen, [0, 2]);
    }
}
