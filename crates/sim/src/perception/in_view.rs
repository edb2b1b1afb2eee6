//! Which landmarks a camera has fully in view, and where they truly are from the robot: a marker
//! when both its bands are inside the image, a goal edge when its post is from the ground to the
//! goal's top, and no robot hiding either end. Both the modelled perception and the fit of the
//! observation model use it.

use cmpack_field::{Field, LandmarkKind};
use cmpack_localization::{LandmarkId, LandmarkMap};

use crate::perception::Sight;

/// A landmark in view, with its true range and bearing from the robot-frame origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LandmarkInView {
    /// Which landmark.
    pub landmark: LandmarkId,
    /// What kind.
    pub kind: LandmarkKind,
    /// Its ground distance from the robot-frame origin, metres.
    pub range: f64,
    /// Its bearing from the robot's heading, radians.
    pub bearing: f64,
}

/// The vertical stretch of each landmark that must be in view: from and to which height, metres.
fn visible_stretch(field: &Field, kind: LandmarkKind) -> (f64, f64) {
    match kind {
        LandmarkKind::Marker => (field.marker_shape.base_top_height(), field.marker_shape.top_height),
        LandmarkKind::GoalLeftEdge | LandmarkKind::GoalRightEdge => (0.0, field.goals.height),
    }
}

/// The landmarks of `map` (on `field`) that `sight` has fully in view: both ends of the stretch
/// that must be seen inside the image and neither hidden by a robot.
pub fn landmarks_in_view(field: &Field, map: &LandmarkMap, sight: &Sight) -> Vec<LandmarkInView> {
    map.iter()
        .filter_map(|(id, landmark)| {
            let (low, high) = visible_stretch(field, landmark.kind);
            let seen =
                sight.sees(&landmark.position.with_z(low), None) && sight.sees(&landmark.position.with_z(high), None);
            seen.then(|| {
                let (range, bearing) = sight.range_and_bearing(&landmark.position);
                LandmarkInView { landmark: id, kind: landmark.kind, range, bearing }
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::perception::{BodyShape, RobotBodies};
    use crate::render::RobotAppearance;
    use cmpack_aibo::{BodyPosture, CameraModel, HeadAngles, HeadGeometry};
    use cmpack_geometry::Isometry2;

    #[test]
    fn facing_the_attacked_goal_from_midfield_shows_its_edges_and_not_the_defended_ones() {
        let (field, head) = (Field::default(), HeadGeometry::default());
        let map = LandmarkMap::from_field(&field);
        let posture = BodyPosture::default();
        let camera = CameraModel::new(&head, &posture, &HeadAngles::level(&posture, &head).unwrap());
        let robot_to_field = Isometry2::new(0.5, 0.0, 0.0);
        let shape = BodyShape::new(&RobotAppearance::default());
        let seen =
            landmarks_in_view(&field, &map, &Sight::new(&camera, robot_to_field, 2.0, RobotBodies::new(&shape, &[])));
        let names: Vec<&str> = seen.iter().map(|in_view| map.get(in_view.landmark).unwrap().name.as_str()).collect();
        assert!(names.contains(&"attacked-goal-left-edge") && names.contains(&"attacked-goal-right-edge"), "{names:?}");
        assert!(!names.iter().any(|name| name.starts_with("defended")), "{names:?}");
        let left = seen.iter().find(|in_view| in_view.kind == LandmarkKind::GoalLeftEdge).unwrap();
        assert!((left.range - 1.7f64.hypot(0.3)).abs() < 1e-9 && left.bearing > 0.0);
        let in_front_of_the_left_post = [Isometry2::new(1.35, 0.15, 0.0)];
        let sight = Sight::new(&camera, robot_to_field, 2.0, RobotBodies::new(&shape, &in_front_of_the_left_post));
        let kinds: Vec<LandmarkKind> = landmarks_in_view(&field, &map, &sight).iter().map(|seen| seen.kind).collect();
        assert!(kinds.contains(&LandmarkKind::GoalRightEdge) && !kinds.contains(&LandmarkKind::GoalLeftEdge));
    }
}
