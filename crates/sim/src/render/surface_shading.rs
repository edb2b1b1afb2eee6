//! The colour of a surface where a ray meets it, before the lens and the sensor: its palette colour
//! (YUV), shaded by how far its face turns from the light, the ball brighter on top. The sky is not shaded.

use cmpack_geometry::Vector3;
use cmpack_geometry::frames::Field;

use crate::render::{CameraEffects, Palette, Surface};

/// The palette in YUV and the light, worked out once for a renderer.
#[derive(Debug, Clone)]
pub struct SurfaceShading {
    effects: CameraEffects,
    base_colours: [[f32; 3]; Surface::COUNT],
    light: Vector3<Field>,
    facing_up: [[f32; 3]; Surface::COUNT],
}

impl SurfaceShading {
    /// The shading of `palette`'s colours under `effects`.
    pub fn new(palette: &Palette, effects: &CameraEffects) -> Self {
        let mut shading = Self {
            effects: *effects,
            base_colours: Surface::ALL.map(|surface| palette.yuv(surface)),
            light: effects.unit_light_direction(),
            facing_up: [[0.0; 3]; Surface::COUNT],
        };
        shading.facing_up = Surface::ALL.map(|surface| shading.colour(surface, &Vector3::z_axis()));
        shading
    }

    /// The colour of `surface` where its unit normal is `normal`.
    pub fn colour(&self, surface: Surface, normal: &Vector3<Field>) -> [f32; 3] {
        let mut colour = self.base_colours[surface as usize];
        if surface != Surface::Sky {
            colour = self.effects.shade(colour, normal.dot(&self.light).max(0.0) as f32);
        }
        if surface == Surface::Orange {
            colour[0] *= self.effects.ball_brightness(normal.z as f32);
        }
        colour
    }

    /// The colour of `surface` on a face turned straight up (the ground), as [`Self::colour`] gives it.
    #[inline(always)]
    pub fn colour_facing_up(&self, surface: Surface) -> [f32; 3] {
        self.facing_up[surface as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_turned_from_the_light_are_darker_the_sky_never_and_clean_effects_keep_the_palette() {
        let palette = Palette::default();
        let shading = SurfaceShading::new(&palette, &CameraEffects::default());
        let away = -Vector3::z_axis();
        assert!(shading.colour(Surface::Wall, &away)[0] < shading.colour_facing_up(Surface::Wall)[0]);
        assert_eq!(shading.colour(Surface::Sky, &away), palette.yuv(Surface::Sky));
        assert!(shading.colour(Surface::Orange, &Vector3::z_axis())[0] > shading.colour(Surface::Orange, &away)[0]);
        let clean = SurfaceShading::new(&palette, &CameraEffects::clean());
        for surface in Surface::ALL {
            assert_eq!(clean.colour(surface, &away), palette.yuv(surface), "{surface:?}");
        }
    }
}
