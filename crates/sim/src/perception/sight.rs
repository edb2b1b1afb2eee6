//! What one camera can see: a point is in sight when it projects in front of the lens at least a
//! margin inside the image's border and no robot's body stands between it and the lens.

use cmpack_aibo::CameraModel;
use cmpack_geometry::frames::{Field, Robot};
use cmpack_geometry::{Isometry2, Isometry3, Point2, Point3};

use crate::perception::RobotBodies;

/// A camera on a robot, with the robots that may stand in its way.
#[derive(Debug, Clone)]
pub struct Sight<'a> {
    camera: &'a CameraModel,
    robot_to_field: Isometry3<Robot, Field>,
    lens_in_field: Point3<Field>,
    margin: f64,
    bodies: RobotBodies<'a>,
}

impl<'a> Sight<'a> {
    /// What `camera`, on a robot at `robot_to_field`, sees at least `margin` pixels inside the
    /// image past `bodies`.
    pub fn new(
        camera: &'a CameraModel,
        robot_to_field: Isometry2<Robot, Field>,
        margin: f64,
        bodies: RobotBodies<'a>,
    ) -> Self {
        let robot_to_field = robot_to_field.to_3d();
        let lens_in_field = robot_to_field.transform(camera.position_in_robot());
        Self { camera, robot_to_field, lens_in_field, margin, bodies }
    }

    /// The robots that may stand in the way.
    pub fn bodies(&self) -> &RobotBodies<'a> {
        &self.bodies
    }

    /// A field-frame point in the viewing robot's frame.
    pub fn in_robot(&self, point: &Point3<Field>) -> Point3<Robot> {
        self.robot_to_field.inverse_transform(*point)
    }

    /// The ground range and bearing of a field-frame point from the viewing robot-frame origin.
    pub fn range_and_bearing(&self, point: &Point2<Field>) -> (f64, f64) {
        let in_robot = self.in_robot(&point.with_z(0.0)).xy().coords();
        (in_robot.norm(), in_robot.angle())
    }

    /// Whether `point` projects inside the image, at least the margin from its border.
    pub fn in_image(&self, point: &Point3<Field>) -> bool {
        let (width, height) = (f64::from(self.camera.intrinsics.width), f64::from(self.camera.intrinsics.height));
        let margin = self.margin;
        self.camera.project(&self.in_robot(point)).is_some_and(|pixel| {
            pixel.x >= margin && pixel.x <= width - margin && pixel.y >= margin && pixel.y <= height - margin
        })
    }

    /// Whether `point` is in the image and no robot but robot `own_body` (the one the point is on,
    /// if any) hides it.
    pub fn sees(&self, point: &Point3<Field>, own_body: Option<usize>) -> bool {
        self.in_image(point) && !self.bodies.hide(&self.lens_in_field, point, own_body)
    }
}
