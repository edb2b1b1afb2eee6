//! What every high-level detector reports about one object: where it is in the robot frame, the
//! angles it subtends, how sure the detector is, and which regions it was made from.

use cmpack_geometry::Point3;
use cmpack_geometry::frames::Robot;

use crate::low_level::sort::RegionId;

/// One object found in one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct VisualObject {
    /// The object's reference point in the robot frame, metres.
    pub position_in_robot: Point3<Robot>,
    /// Distance from the robot-frame origin to the point, on the ground plane, metres.
    pub distance: f64,
    /// Bearing of the point from the robot-frame origin, radians, counter-clockwise from +x.
    pub bearing: f64,
    /// Bearing of the object's leftmost image extent, seen from the camera, radians.
    pub left_angle: f64,
    /// Bearing of the object's rightmost image extent, seen from the camera, radians.
    pub right_angle: f64,
    /// 0 = surely not the object, 1 = no reason to doubt it.
    pub confidence: f64,
    /// The regions of the segmentation it was made from.
    pub region_ids: Vec<RegionId>,
}

impl VisualObject {
    /// An object at `position_in_robot`, spanning `left_angle` to `right_angle`; the confidence is clamped to [0, 1].
    pub fn new(
        position_in_robot: Point3<Robot>,
        left_angle: f64,
        right_angle: f64,
        confidence: f64,
        region_ids: Vec<RegionId>,
    ) -> Self {
        Self {
            position_in_robot,
            distance: position_in_robot.x.hypot(position_in_robot.y),
            bearing: position_in_robot.y.atan2(position_in_robot.x),
            left_angle,
            right_angle,
            confidence: confidence.clamp(0.0, 1.0),
            region_ids,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_and_bearing_follow_the_position_and_confidence_is_clamped() {
        let object = VisualObject::new(Point3::new(0.0, 2.0, 0.3), 1.7, 1.4, 1.3, vec![4]);
        assert!((object.distance - 2.0).abs() < 1e-12);
        assert!((object.bearing - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert_eq!(object.confidence, 1.0);
        assert_eq!(VisualObject::new(Point3::origin(), 0.0, 0.0, -0.5, vec![]).confidence, 0.0);
    }
}
