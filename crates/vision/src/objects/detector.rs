//! All the high-level detectors together: one call turns a segmentation and the camera it was seen
//! through into everything the frame shows.

use cmpack_aibo::CameraModel;
use cmpack_field::Field;

use crate::low_level::segmenter::Segmentation;
use crate::objects::{
    BallDetector, GoalDetector, GoalPercept, MarkerDetector, MarkerPercept, ObjectParameters, RobotDetector,
    RobotPercept, VisualObject,
};

/// What one frame shows.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Percepts {
    /// The ball, if seen.
    pub ball: Option<VisualObject>,
    /// The markers, most confident first.
    pub markers: Vec<MarkerPercept>,
    /// The goals seen.
    pub goals: Vec<GoalPercept>,
    /// The robots, most confident first.
    pub robots: Vec<RobotPercept>,
}

/// The four detectors, set up for one field.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectDetector {
    /// The ball detector.
    pub ball: BallDetector,
    /// The marker detector.
    pub marker: MarkerDetector,
    /// The goal detector.
    pub goal: GoalDetector,
    /// The robot detector.
    pub robot: RobotDetector,
}

impl ObjectDetector {
    /// The detectors with `parameters`, for the ball, markers and goals of `field`.
    pub fn new(parameters: ObjectParameters, field: &Field) -> Self {
        Self {
            ball: BallDetector { parameters: parameters.ball, radius: field.ball.radius() },
            marker: MarkerDetector {
                parameters: parameters.marker,
                band_height: field.marker_shape.band_height,
                radius: field.marker_shape.radius,
                markers: field.markers.clone(),
            },
            goal: GoalDetector { parameters: parameters.goal, goal_height: field.goals.height },
            robot: RobotDetector { parameters: parameters.robot },
        }
    }

    /// Everything `segmentation`, seen through `camera`, shows.
    pub fn detect(&self, segmentation: &Segmentation, camera: &CameraModel) -> Percepts {
        Percepts {
            ball: self.ball.detect(segmentation, camera),
            markers: self.marker.detect(segmentation, camera),
            goals: self.goal.detect(segmentation, camera),
            robots: self.robot.detect(segmentation, camera),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::{full_frame_camera, segmentation_drawn};
    use cmpack_field::FieldColor;

    #[test]
    fn an_empty_field_shows_nothing_and_a_lone_ball_only_the_ball() {
        let detector = ObjectDetector::new(ObjectParameters::default(), &Field::default());
        let camera = full_frame_camera(-0.5, 0.0, 0.0);
        let carpet = segmentation_drawn(176, 144, FieldColor::Green, &[]);
        assert_eq!(detector.detect(&carpet, &camera), Percepts::default());
        let radius = Field::default().ball.radius();
        let centre = camera.project(&cmpack_geometry::Point3::new(0.5, 0.0, radius)).unwrap();
        let side = camera.project(&cmpack_geometry::Point3::new(0.5, radius, radius)).unwrap();
        let ball =
            |x: usize, y: usize| (x as f64 + 0.5 - centre.x).hypot(y as f64 + 0.5 - centre.y) < centre.x - side.x;
        let with_ball = segmentation_drawn(176, 144, FieldColor::Green, &[(FieldColor::Orange, &ball)]);
        let percepts = detector.detect(&with_ball, &camera);
        assert!(percepts.ball.is_some());
        assert!(percepts.markers.is_empty() && percepts.goals.is_empty() && percepts.robots.is_empty());
    }
}
