//! The renderer, row by row: each pixel's ray against the ground, then each shape over the part of
//! the row inside the shape's screen rectangle; the nearest hit's shaded colour through the
//! vignetting and the sensor noise, and its class and object in the labels.

use cmpack_aibo::CameraModel;
use cmpack_geometry::Isometry3;
use cmpack_geometry::frames::{Camera, Field};
use cmpack_vision::YuvImage;
use rand::Rng;

use crate::render::pixel_rays::PixelRays;
use crate::render::row_hits::RowHits;
use crate::render::screen_bounds::ScreenRectangles;
use crate::render::sensor_noise::SensorNoise;
use crate::render::surface_shading::SurfaceShading;
use crate::render::vignetting::VignettingTable;
use crate::render::{LabelImage, RenderParameters, RobotAppearance, Scene, SceneObjects, SceneShapes, YuvFrame};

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
    shading: SurfaceShading,
    noise: SensorNoise,
    appearance: RobotAppearance,
    rectangles: ScreenRectangles,
    row: RowHits,
    vignetting: VignettingTable,
}

impl Renderer {
    /// A renderer with these colours, camera effects and robot looks.
    pub fn new(parameters: RenderParameters) -> Self {
        Self {
            shading: SurfaceShading::new(&parameters.palette, &parameters.effects),
            noise: SensorNoise::new(&parameters.effects),
            appearance: parameters.robot_appearance,
            rectangles: ScreenRectangles::default(),
            row: RowHits::default(),
            vignetting: VignettingTable::new(&parameters.effects),
        }
    }

    /// Renders what the scene's viewer sees; `rng` drives the sensor noise (same seed, same bytes).
    pub fn render<R: Rng + ?Sized>(&mut self, scene: &Scene, rng: &mut R) -> RenderedView {
        let camera = scene.camera();
        let (width, height) = (camera.intrinsics.width, camera.intrinsics.height);
        let mut frame = YuvFrame::new(width, height);
        let mut labels = LabelImage::new(width, height);
        let objects = self.draw(scene, rng, [&mut frame.y, &mut frame.u, &mut frame.v], Some(&mut labels));
        RenderedView { frame, labels, objects, camera, camera_to_field: scene.camera_to_field() }
    }

    /// Renders only the camera frame of what the scene's viewer sees into `image` (made the
    /// camera's size first if it is not): the same bytes as [`Self::render`]'s frame, without the
    /// labels and without new memory, for a camera that renders frame after frame; a message when
    /// the camera's size is not an image's.
    pub fn render_frame_into<R: Rng + ?Sized>(
        &mut self,
        scene: &Scene,
        rng: &mut R,
        image: &mut YuvImage,
    ) -> Result<(), String> {
        let intrinsics = scene.camera().intrinsics;
        let (width, height) = (intrinsics.width as usize, intrinsics.height as usize);
        if (image.width(), image.height()) != (width, height) {
            *image = YuvImage::zeroed(width, height)?;
        }
        self.draw(scene, rng, image.planes_mut(), None);
        Ok(())
    }

    /// Draws the scene row by row into `planes` (Y, U, V, each the camera's size), and into
    /// `labels` when given; the objects the labels refer to.
    fn draw<R: Rng + ?Sized>(
        &mut self,
        scene: &Scene,
        rng: &mut R,
        planes: [&mut [u8]; 3],
        mut labels: Option<&mut LabelImage>,
    ) -> SceneObjects {
        let camera_to_field = scene.camera_to_field();
        let intrinsics = scene.camera().intrinsics;
        let built = SceneShapes::new(scene, &self.appearance);
        self.rectangles.fill(&built.shapes, &camera_to_field, &intrinsics);
        let rays = PixelRays::new(&camera_to_field, &intrinsics);
        let (width, height) = (intrinsics.width, intrinsics.height);
        self.vignetting.fit(width, height);
        self.row.set_colours_only(labels.is_none());
        let mut noise = self.noise.frame(rng);
        let [y_plane, u_plane, v_plane] = planes;
        for y in 0..height {
            let row_rays = rays.row(y);
            self.row.start_with_ground(width, &row_rays, &built.ground, &self.shading);
            for (index, columns) in self.rectangles.in_row(y) {
                self.row.add_shape(&built.shapes[index], columns, &row_rays, &self.shading);
            }
            let pixels = (y * width) as usize..((y + 1) * width) as usize;
            let bytes = [&mut *y_plane, &mut *u_plane, &mut *v_plane].map(|plane| &mut plane[pixels.clone()]);
            noise.noisy_row(self.row.colours(), self.vignetting.row(y), bytes);
            if let Some(labels) = labels.as_deref_mut() {
                labels.classes[pixels.clone()].copy_from_slice(self.row.classes());
                labels.objects[pixels].copy_from_slice(self.row.objects());
            }
        }
        built.objects
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{RobotPlacement, Team, Viewer};
    use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
    use cmpack_geometry::{Isometry2, Point2};
    use rand::RngExt;

    #[test]
    fn a_frame_rendered_into_an_image_is_the_rendered_views_frame() {
        let geometry = HeadGeometry::default();
        let head = HeadAngles::new(-0.2, 0.3, 0.0, &geometry).unwrap();
        let viewer = Viewer { robot_to_field: Isometry2::new(-0.4, 0.1, 0.2), posture: BodyPosture::default(), head };
        let robots = vec![RobotPlacement { team: Team::Blue, robot_to_field: Isometry2::new(0.3, 0.2, 1.0) }];
        let scene =
            Scene::new(cmpack_field::Field::default(), geometry, viewer, Some(Point2::new(0.2, 0.0)), robots).unwrap();
        let mut renderer = Renderer::new(RenderParameters::default());
        let view = renderer.render(&scene, &mut rand_pcg::Pcg64Mcg::new(3));
        // A wrong-sized image is replaced; a second frame reuses it.
        let mut image = YuvImage::zeroed(2, 2).unwrap();
        for _ in 0..2 {
            renderer.render_frame_into(&scene, &mut rand_pcg::Pcg64Mcg::new(3), &mut image).unwrap();
            assert_eq!(image, view.frame.to_yuv_image().unwrap());
        }
    }

    #[test]
    fn screen_rectangles_hide_no_shape_from_any_pixel() {
        let geometry = HeadGeometry::default();
        let posture = BodyPosture::default();
        let robots = [(Team::Red, 0.5, 0.1, 2.0), (Team::Blue, 0.25, -0.15, 0.7), (Team::Red, 1.9, 0.0, 3.0)]
            .map(|(team, x, y, theta)| RobotPlacement { team, robot_to_field: Isometry2::new(x, y, theta) })
            .to_vec();
        let parameters = RenderParameters::clean();
        let mut renderer = Renderer::new(parameters);
        // Three chosen views and twelve drawn ones, near the robots (some within a body length,
        // clipped at the lens plane) and across the field, the head anywhere in its range.
        let mut rng = rand_pcg::Pcg64Mcg::new(11);
        let drawn = (0..12).map(|_| {
            let pose =
                Isometry2::new(rng.random_range(-0.4..1.2), rng.random_range(-0.5..0.5), rng.random_range(-3.1..3.1));
            (pose, [rng.random_range(-1.2..0.5), rng.random_range(-1.5..1.5), rng.random_range(-0.5..0.5)])
        });
        let chosen = [
            (Isometry2::new(0.0, 0.0, 0.0), [0.0, 0.0, 0.0]),
            (Isometry2::new(1.2, 1.2, 0.8), [-0.4, 0.5, 0.3]),
            (Isometry2::new(-2.0, -0.5, 0.3), [0.2, -1.2, -0.4]),
        ];
        for (pose, [tilt, pan, roll]) in chosen.into_iter().chain(drawn.collect::<Vec<_>>()) {
            let head = HeadAngles::new(tilt, pan, roll, &geometry).unwrap();
            let viewer = Viewer { robot_to_field: pose, posture, head };
            let ball = Some(Point2::new(0.3, 0.05));
            let scene =
                Scene::new(cmpack_field::Field::default(), geometry.clone(), viewer, ball, robots.clone()).unwrap();
            let view = renderer.render(&scene, &mut rand_pcg::Pcg64Mcg::new(0));
            let built = SceneShapes::new(&scene, &parameters.robot_appearance);
            let intrinsics = view.camera.intrinsics;
            let rays = PixelRays::new(&view.camera_to_field, &intrinsics);
            let mut every_shape_everywhere = RowHits::default();
            for y in 0..intrinsics.height {
                every_shape_everywhere.start_with_ground(
                    intrinsics.width,
                    &rays.row(y),
                    &built.ground,
                    &renderer.shading,
                );
                for shape in &built.shapes {
                    every_shape_everywhere.add_shape(shape, 0..=intrinsics.width - 1, &rays.row(y), &renderer.shading);
                }
                for (x, &object) in (0..intrinsics.width).zip(every_shape_everywhere.objects()) {
                    assert_eq!(view.labels.object_at(x, y), object, "pose {pose:?}, pixel ({x}, {y})");
                }
            }
        }
    }
}
