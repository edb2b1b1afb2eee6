//! What the camera does to the scene's colours: shading of faces turned from the light, the ball
//! brighter on top, the ERS-210's strong vignetting and per-pixel sensor noise (drawn in
//! `sensor_noise.rs`). Each is a parameter; all of them off gives the palette's colours exactly.

use cmpack_geometry::Vector3;
use cmpack_geometry::frames::Field;
use serde::{Deserialize, Serialize};

/// The camera-effect parameters, loadable from TOML (unknown keys refused) with these defaults.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CameraEffects {
    /// Standard deviation of the noise added to Y, in Y steps.
    pub luma_noise: f32,
    /// Standard deviation of the noise added to U and V, in steps.
    pub chroma_noise: f32,
    /// Fraction of Y lost in the image corners (`1 - vignetting * r^2`, `r = 1` at a corner).
    pub vignetting: f32,
    /// Fraction of Y lost on a face turned fully away from the light.
    pub shading: f32,
    /// Fraction of saturation lost on a face turned fully away from the light (the colour shift of shaded faces).
    pub shade_desaturation: f32,
    /// How much brighter the top of the ball is than its middle, and its bottom darker: `Y * (1 + k * n_z)`.
    pub ball_top_brightening: f32,
    /// Direction towards the light, field frame (need not be unit length).
    pub light_direction: [f64; 3],
}

impl Default for CameraEffects {
    fn default() -> Self {
        Self {
            luma_noise: 3.0,
            chroma_noise: 2.0,
            vignetting: 0.35,
            shading: 0.25,
            shade_desaturation: 0.25,
            ball_top_brightening: 0.15,
            light_direction: [0.3, 0.2, 1.0],
        }
    }
}

impl CameraEffects {
    /// No noise, no vignetting, no shading: every pixel shows its palette colour.
    pub fn clean() -> Self {
        Self {
            luma_noise: 0.0,
            chroma_noise: 0.0,
            vignetting: 0.0,
            shading: 0.0,
            shade_desaturation: 0.0,
            ball_top_brightening: 0.0,
            light_direction: CameraEffects::default().light_direction,
        }
    }

    /// The unit vector towards the light, field frame.
    pub fn unit_light_direction(&self) -> Vector3<Field> {
        let [x, y, z] = self.light_direction;
        Vector3::new(x, y, z).normalize()
    }

    /// A surface colour shaded for a face whose unit normal has `lighting = max(0, n . light)`.
    #[inline]
    pub fn shade(&self, yuv: [f32; 3], lighting: f32) -> [f32; 3] {
        let darkness = 1.0 - lighting.clamp(0.0, 1.0);
        let luma_factor = 1.0 - self.shading * darkness;
        let chroma_factor = 1.0 - self.shade_desaturation * darkness;
        [yuv[0] * luma_factor, 128.0 + (yuv[1] - 128.0) * chroma_factor, 128.0 + (yuv[2] - 128.0) * chroma_factor]
    }

    /// The factor on the ball's Y where its unit normal has vertical component `normal_z`.
    #[inline]
    pub fn ball_brightness(&self, normal_z: f32) -> f32 {
        1.0 + self.ball_top_brightening * normal_z
    }

    /// The vignetting factor on Y at squared normalised radius `radius_squared` (0 at the centre, 1 at a corner).
    #[inline]
    pub fn vignetting_factor(&self, radius_squared: f32) -> f32 {
        1.0 - self.vignetting * radius_squared
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clean_effects_leave_the_colour_alone() {
        let clean = CameraEffects::clean();
        let colour = [100.4, 60.6, 200.0];
        let shaded = clean.shade(colour, 0.1);
        assert_eq!(shaded, colour);
        assert_eq!(clean.vignetting_factor(1.0) * clean.ball_brightness(-1.0), 1.0);
    }

    #[test]
    fn shaded_faces_are_darker_and_less_saturated() {
        let effects = CameraEffects::default();
        let [y, u, v] = effects.shade([200.0, 60.0, 200.0], 0.0);
        assert!(y < 200.0 && u > 60.0 && u < 128.0 && v < 200.0 && v > 128.0);
        assert!(effects.vignetting_factor(1.0) < effects.vignetting_factor(0.0));
        assert!(effects.ball_brightness(1.0) > effects.ball_brightness(-1.0));
    }
}
