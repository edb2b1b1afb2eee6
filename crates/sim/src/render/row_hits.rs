//! The nearest hit so far at each pixel of one image row: first the ground (or the sky, where the
//! ray rises), then each shape over the columns where it may be seen; a shape takes a pixel only
//! where it is strictly nearer, so shapes added in shape order give the same picture as testing
//! them all at every pixel.

use std::ops::RangeInclusive;

use cmpack_geometry::Vector3;

use crate::render::pixel_rays::RowRays;
use crate::render::shapes::{Ground, Hit, PixelRay, Shape};
use crate::render::surface_shading::SurfaceShading;
use crate::render::{ObjectId, Surface, fixed_ids};

/// What one pixel shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PixelHit {
    /// Ray parameter of the hit (infinite for the sky).
    pub distance: f64,
    /// The surface's colour there, before the lens and the sensor.
    pub colour: [f32; 3],
    /// The surface.
    pub surface: Surface,
    /// The object.
    pub object: ObjectId,
}

/// One row's hits; reused from row to row.
#[derive(Debug, Clone, Default)]
pub struct RowHits {
    hits: Vec<PixelHit>,
}

impl RowHits {
    /// Starts a row of `width` pixels with what its rays meet on the ground, or the sky.
    pub fn start_with_ground(&mut self, width: u32, rays: &RowRays, ground: &Ground, shading: &SurfaceShading) {
        let sky = PixelHit {
            distance: f64::INFINITY,
            colour: shading.colour(Surface::Sky, &Vector3::z_axis()),
            surface: Surface::Sky,
            object: fixed_ids::SKY,
        };
        let origin = rays.origin;
        self.hits.clear();
        self.hits.extend((0..width).map(|x| {
            let direction = rays.direction(x);
            if direction.z >= 0.0 {
                return sky;
            }
            let distance = -origin.z / direction.z;
            let (surface, object) =
                ground.surface_at(origin.x + direction.x * distance, origin.y + direction.y * distance);
            PixelHit { distance, colour: shading.colour_facing_up(surface), surface, object }
        }));
    }

    /// Lets `shape` take the pixels of `columns` where it is nearer than what they show.
    pub fn add_shape(&mut self, shape: &Shape, columns: RangeInclusive<u32>, rays: &RowRays, shading: &SurfaceShading) {
        // One loop per kind of shape, so that each kind's intersection is inlined into its loop.
        match shape {
            Shape::Quad(quad) => self.add_hits(columns, rays, shading, |ray, nearest| quad.intersect(ray, nearest)),
            Shape::Cylinder(cylinder) => {
                self.add_hits(columns, rays, shading, |ray, nearest| cylinder.intersect(ray, nearest))
            }
            Shape::Sphere(sphere) => {
                self.add_hits(columns, rays, shading, |ray, nearest| sphere.intersect(ray, nearest))
            }
            Shape::Box(part) => self.add_hits(columns, rays, shading, |ray, nearest| part.intersect(ray, nearest)),
        }
    }

    fn add_hits(
        &mut self,
        columns: RangeInclusive<u32>,
        rays: &RowRays,
        shading: &SurfaceShading,
        intersect: impl Fn(&PixelRay, f64) -> Option<Hit>,
    ) {
        for x in columns {
            let best = &mut self.hits[x as usize];
            if let Some(hit) = intersect(&rays.ray(x), best.distance) {
                let colour = shading.colour(hit.surface, &hit.normal);
                *best = PixelHit { distance: hit.distance, colour, surface: hit.surface, object: hit.object };
            }
        }
    }

    /// The row's hits, column by column.
    pub fn hits(&self) -> &[PixelHit] {
        &self.hits
    }
}
