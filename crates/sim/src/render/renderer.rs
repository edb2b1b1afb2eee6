//! The renderer: one ray per pixel centre against the ground and the shapes of the pixel's tile,
//! the nearest hit's palette colour through the camera effects, and its class and object in the labels.

use cmpack_aibo::CameraModel;
use cmpack_geometry::frames::{Camera, Field};
use cmpack_geometry::{Isometry3, Vector3};
use rand::Rng;

use crate::render::screen_bounds::TileLists;
use crate::render::shapes::{Hit, PixelRay, Shape};
use crate::render::{
    CameraEffects, LabelImage, Palette, RenderParameters, RobotAppearance, Scene, SceneObjects, SceneShapes, Surface,
    YuvFrame, fixed_ids,
};

/// One rendered view and what it shows.
#[derive(Debug, Clone)]
pub struct RenderedView {
    /// The camera frame.
    pub frame: YuvFrame,
    /// Colour class and object per pixel.
    pub labels: LabelImage,
    /// The objects the object ids refer to.
    pub objects: SceneObjects,
    /// The viewer's camera in its robot frame.
    pub camera: CameraModel,
    /// The viewer's camera in the field frame.
    pub camera_to_field: Isometry3<Camera, Field>,
}

/// Renders scenes; keeps its per-frame working memory between frames.
#[derive(Debug, Clone)]
pub struct Renderer {
    palette: Palette,
    effects: CameraEffects,
    appearance: RobotAppearance,
    tiles: TileLists,
}

impl Renderer {
    /// A renderer with these colours, camera effects and robot looks.
    pub fn new(parameters: RenderParameters) -> Self {
        Self {
            palette: parameters.palette,
            effects: parameters.effects,
            appearance: parameters.robot_appearance,
            tiles: TileLists::default(),
        }
    }

    /// Renders what the scene's viewer sees; `rng` drives the sensor noise (same seed, same bytes).
    pub fn render<R: Rng + ?Sized>(&mut self, scene: &Scene, rng: &mut R) -> RenderedView {
        let camera = scene.camera();
        let camera_to_field = scene.camera_to_field();
        let intrinsics = camera.intrinsics;
        let built = SceneShapes::new(scene, &self.appearance);
        self.tiles.fill(&built.shapes, &camera_to_field, &intrinsics);
        let base_colours = Surface::ALL.map(|surface| self.palette.yuv(surface));
        let light = self.effects.unit_light_direction();

        let (width, height) = (intrinsics.width, intrinsics.height);
        let mut frame = YuvFrame::new(width, height);
        let mut labels = LabelImage::new(width, height);
        let origin = camera_to_field.origin();
        // The ray through (u, v) is R * (1, -(u - cu)/fx, -(v - cv)/fy).
        let per_u = camera_to_field.rotate(Vector3::new(0.0, -1.0 / intrinsics.fx, 0.0));
        let per_v = camera_to_field.rotate(Vector3::new(0.0, 0.0, -1.0 / intrinsics.fy));
        let through_centre = camera_to_field.rotate(Vector3::x_axis());
        let (centre_u, centre_v) = (intrinsics.centre_u(), intrinsics.centre_v());
        for y in 0..height {
            let row_direction = through_centre + per_v * (f64::from(y) + 0.5 - centre_v);
            let vertical_position = ((f64::from(y) + 0.5 - centre_v) / centre_v) as f32;
            for x in 0..width {
                let direction = row_direction + per_u * (f64::from(x) + 0.5 - centre_u);
                let ray = PixelRay { origin, direction };
                let hit = nearest_hit(&built, self.tiles.at_pixel(x, y), &ray);
                let mut colour = base_colours[hit.surface as usize];
                if hit.surface != Surface::Sky {
                    colour = self.effects.shade(colour, hit.normal.dot(&light).max(0.0) as f32);
                }
                if hit.surface == Surface::Orange {
                    colour[0] *= self.effects.ball_brightness(hit.normal.z as f32);
                }
                let horizontal_position = ((f64::from(x) + 0.5 - centre_u) / centre_u) as f32;
                let radius_squared =
                    (horizontal_position * horizontal_position + vertical_position * vertical_position) / 2.0;
                colour[0] *= self.effects.vignetting_factor(radius_squared);
                let [luma, u, v] = self.effects.noisy_pixel(colour, rng);
                let index = (y * width + x) as usize;
                frame.y[index] = luma;
                frame.u[index] = u;
                frame.v[index] = v;
                labels.classes[index] = hit.surface.class().index();
                labels.objects[index] = hit.object;
            }
        }
        RenderedView { frame, labels, objects: built.objects, camera, camera_to_field }
    }
}

/// The nearest of the ground (or the sky, when the ray rises) and the listed shapes.
#[inline(always)]
fn nearest_hit(built: &SceneShapes, candidates: &[u32], ray: &PixelRay) -> Hit {
    let mut best = if ray.direction.z < 0.0 {
        let distance = -ray.origin.z / ray.direction.z;
        let point = ray.at(distance);
        let (surface, object) = built.ground.surface_at(point.x, point.y);
        Hit { distance, normal: Vector3::z_axis(), surface, object }
    } else {
        Hit { distance: f64::INFINITY, normal: Vector3::z_axis(), surface: Surface::Sky, object: fixed_ids::SKY }
    };
    for &index in candidates {
        let shape: &Shape = &built.shapes[index as usize];
        if let Some(hit) = shape.intersect(ray, best.distance) {
            best = hit;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{RobotPlacement, Team, Viewer};
    use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
    use cmpack_geometry::{Isometry2, Point2};

    #[test]
    fn tile_culling_hides_no_shape_from_any_pixel() {
        let geometry = HeadGeometry::default();
        let posture = BodyPosture::default();
        let robots = [(Team::Red, 0.5, 0.1, 2.0), (Team::Blue, 0.25, -0.15, 0.7), (Team::Red, 1.9, 0.0, 3.0)]
            .map(|(team, x, y, theta)| RobotPlacement { team, robot_to_field: Isometry2::new(x, y, theta) })
            .to_vec();
        for (pose, [tilt, pan, roll]) in [
            (Isometry2::new(0.0, 0.0, 0.0), [0.0, 0.0, 0.0]),
            (Isometry2::new(1.2, 1.2, 0.8), [-0.4, 0.5, 0.3]),
            (Isometry2::new(-2.0, -0.5, 0.3), [0.2, -1.2, -0.4]),
        ] {
            let head = HeadAngles::new(tilt, pan, roll, &geometry).unwrap();
            let viewer = Viewer { robot_to_field: pose, posture, head };
            let ball = Some(Point2::new(0.3, 0.05));
            let scene =
                Scene::new(cmpack_field::Field::default(), geometry.clone(), viewer, ball, robots.clone()).unwrap();
            let built = SceneShapes::new(&scene, &RobotAppearance::default());
            let camera_to_field = scene.camera_to_field();
            let intrinsics = scene.camera().intrinsics;
            let mut tiles = TileLists::default();
            tiles.fill(&built.shapes, &camera_to_field, &intrinsics);
            let every_shape: Vec<u32> = (0..built.shapes.len() as u32).collect();
            for y in 0..intrinsics.height {
                for x in 0..intrinsics.width {
                    let centre = Point2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
                    let direction = camera_to_field.rotate(intrinsics.direction_in_camera(&centre));
                    let ray = PixelRay { origin: camera_to_field.origin(), direction };
                    let culled = nearest_hit(&built, tiles.at_pixel(x, y), &ray);
                    let brute_force = nearest_hit(&built, &every_shape, &ray);
                    assert_eq!(culled.object, brute_force.object, "pose {pose:?}, pixel ({x}, {y})");
                }
            }
        }
    }
}
