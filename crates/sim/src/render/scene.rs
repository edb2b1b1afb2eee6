//! What a view is rendered from: the field, the viewing robot's pose, posture and head, the ball and the other robots.

use cmpack_aibo::{BodyPosture, CameraModel, HeadAngles, HeadGeometry};
use cmpack_field::{Field, FieldColor};
use cmpack_geometry::frames::{self, Camera, Robot};
use cmpack_geometry::{Isometry2, Isometry3, Point2};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A team, by its uniform colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Team {
    /// Red uniforms.
    Red,
    /// Blue uniforms.
    Blue,
}

impl Team {
    /// The colour class of its uniforms.
    pub fn field_color(self) -> FieldColor {
        match self {
            Team::Red => FieldColor::Red,
            Team::Blue => FieldColor::Blue,
        }
    }
}

/// Another robot on the field.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RobotPlacement {
    /// Its team.
    pub team: Team,
    /// Its robot frame in the field frame.
    pub robot_to_field: Isometry2<Robot, frames::Field>,
}

/// The robot whose camera renders the view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewer {
    /// Its robot frame in the field frame.
    pub robot_to_field: Isometry2<Robot, frames::Field>,
    /// How its body stands.
    pub posture: BodyPosture,
    /// Its head angles (already within the joint limits).
    pub head: HeadAngles,
}

/// Something placed where it cannot be.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SceneError {
    /// A position is neither on the carpet inside the walls nor on a goal's floor.
    #[error("{what} at ({x}, {y}) is off the field")]
    OffField {
        /// What was placed (`viewer pose`, `ball`, `robot 2`).
        what: String,
        /// Field-frame x, metres.
        x: f64,
        /// Field-frame y, metres.
        y: f64,
    },
}

/// A complete, checked scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    field: Field,
    head_geometry: HeadGeometry,
    viewer: Viewer,
    ball_in_field: Option<Point2<frames::Field>>,
    robots: Vec<RobotPlacement>,
}

impl Scene {
    /// A scene; every position must be within the walls: on the carpet or on a goal's floor.
    pub fn new(
        field: Field,
        head_geometry: HeadGeometry,
        viewer: Viewer,
        ball_in_field: Option<Point2<frames::Field>>,
        robots: Vec<RobotPlacement>,
    ) -> Result<Scene, SceneError> {
        // The name is only made for an error.
        let check = |what: &dyn Fn() -> String, x: f64, y: f64| {
            if field.within_walls(x, y) { Ok(()) } else { Err(SceneError::OffField { what: what(), x, y }) }
        };
        check(&|| "viewer pose".to_owned(), viewer.robot_to_field.x(), viewer.robot_to_field.y())?;
        if let Some(ball) = ball_in_field {
            check(&|| "ball".to_owned(), ball.x, ball.y)?;
        }
        for (index, robot) in robots.iter().enumerate() {
            check(&|| format!("robot {index}"), robot.robot_to_field.x(), robot.robot_to_field.y())?;
        }
        Ok(Scene { field, head_geometry, viewer, ball_in_field, robots })
    }

    /// The field.
    pub fn field(&self) -> &Field {
        &self.field
    }

    /// The viewing robot's head and camera numbers.
    pub fn head_geometry(&self) -> &HeadGeometry {
        &self.head_geometry
    }

    /// The viewing robot.
    pub fn viewer(&self) -> &Viewer {
        &self.viewer
    }

    /// The ball's ground position in the field frame, if there is a ball.
    pub fn ball_in_field(&self) -> Option<Point2<frames::Field>> {
        self.ball_in_field
    }

    /// The other robots.
    pub fn robots(&self) -> &[RobotPlacement] {
        &self.robots
    }

    /// The viewer's camera in its robot frame.
    pub fn camera(&self) -> CameraModel {
        CameraModel::new(&self.head_geometry, &self.viewer.posture, &self.viewer.head)
    }

    /// The viewer's camera frame in the field frame.
    pub fn camera_to_field(&self) -> Isometry3<Camera, frames::Field> {
        self.viewer.robot_to_field.to_3d() * self.camera().camera_to_robot
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::Point3;

    fn viewer_at(x: f64, y: f64) -> Viewer {
        let posture = BodyPosture::default();
        let head = HeadAngles::level(&posture, &HeadGeometry::default()).unwrap();
        Viewer { robot_to_field: Isometry2::new(x, y, 0.0), posture, head }
    }

    #[test]
    fn positions_off_the_field_are_refused_naming_what_and_where() {
        let scene = |viewer, ball| Scene::new(Field::default(), HeadGeometry::default(), viewer, ball, vec![]);
        assert!(scene(viewer_at(0.0, 0.0), Some(Point2::new(1.0, 1.0))).is_ok());
        let error = scene(viewer_at(3.0, 0.0), None).unwrap_err().to_string();
        assert!(error.contains("viewer pose") && error.contains("(3, 0)"), "{error}");
        let error = scene(viewer_at(0.0, 0.0), Some(Point2::new(0.0, -1.6))).unwrap_err().to_string();
        assert!(error.contains("ball"), "{error}");
        assert!(scene(viewer_at(0.0, 0.0), Some(Point2::new(2.35, 0.1))).is_ok(), "a ball in the goal");
        assert!(scene(viewer_at(2.25, 0.05), None).is_ok(), "a robot with its head in the goal");
    }

    #[test]
    fn the_camera_in_the_field_follows_the_pose() {
        let mut viewer = viewer_at(1.0, 0.5);
        viewer.robot_to_field = Isometry2::new(1.0, 0.5, std::f64::consts::FRAC_PI_2);
        let scene = Scene::new(Field::default(), HeadGeometry::default(), viewer, None, vec![]).unwrap();
        let lens = scene.camera_to_field().origin();
        let in_robot = scene.camera().position_in_robot();
        assert!((lens - Point3::new(1.0 - in_robot.y, 0.5 + in_robot.x, in_robot.z)).norm() < 1e-12);
    }
}
