//! Scene building shared by the renderer's integration tests.
// Each test binary uses only a part of these helpers.
#![allow(dead_code)]

use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::frames::{self, Image, Robot};
use cmpack_geometry::{Isometry2, Point2, Point3};
use cmpack_sim::render::{
    CameraEffects, RenderParameters, RenderedView, Renderer, RobotPlacement, Scene, SceneObject, Viewer,
};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// A scene on `field` from `pose` with head angles `[tilt, pan, roll]` in the default stance.
pub fn scene(
    field: Field,
    pose: Isometry2<Robot, frames::Field>,
    head: [f64; 3],
    ball: Option<Point2<frames::Field>>,
    robots: Vec<RobotPlacement>,
) -> Scene {
    let geometry = HeadGeometry::default();
    let posture = BodyPosture::default();
    let head = HeadAngles::new(head[0], head[1], head[2], &geometry).unwrap();
    Scene::new(field, geometry, Viewer { robot_to_field: pose, posture, head }, ball, robots).unwrap()
}

/// `scene` rendered with `effects` and noise seed `seed`.
pub fn render(scene: &Scene, effects: CameraEffects, seed: u64) -> RenderedView {
    Renderer::new(RenderParameters { effects, ..RenderParameters::default() })
        .render(scene, &mut Pcg64Mcg::seed_from_u64(seed))
}

/// Where the viewer's camera model (robot frame) projects a field-frame point, in image coordinates.
pub fn image_of(scene: &Scene, view: &RenderedView, point_in_field: Point3<frames::Field>) -> Option<Point2<Image>> {
    let field_to_robot = scene.viewer().robot_to_field.inverse();
    let ground = field_to_robot * point_in_field.xy();
    view.camera.project(&ground.with_z(point_in_field.z))
}

/// The pixel whose area holds the projection of `point_in_field`, if it is in the image.
pub fn pixel_of(scene: &Scene, view: &RenderedView, point_in_field: Point3<frames::Field>) -> Option<(u32, u32)> {
    let image = image_of(scene, view, point_in_field)?;
    let (width, height) = (f64::from(view.labels.width), f64::from(view.labels.height));
    (image.x >= 0.0 && image.y >= 0.0 && image.x < width && image.y < height)
        .then(|| (image.x.floor() as u32, image.y.floor() as u32))
}

/// The object drawn where `point_in_field` projects, if it is in the image.
pub fn object_seen_at<'a>(
    scene: &Scene,
    view: &'a RenderedView,
    point_in_field: Point3<frames::Field>,
) -> Option<&'a SceneObject> {
    let (x, y) = pixel_of(scene, view, point_in_field)?;
    view.objects.get(view.labels.object_at(x, y))
}
