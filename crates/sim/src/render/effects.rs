//! What the camera does to the scene's colours: shading of faces turned from the light, the ball
//! brighter on top, the ERS-210's strong vignetting and per-pixel sensor noise. Each is a parameter;
//! all of them off gives the palette's colours exactly.

use cmpack_geometry::Vector3;
use cmpack_geometry::frames::Field;
use rand::Rng;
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

    /// Adds sensor noise to one pixel and quantises it to bytes; takes two 64-bit draws from `rng`
    /// when there is noise (one for Y, one shared by U and V).
    #[inline]
    pub fn noisy_pixel<R: Rng + ?Sized>(&self, yuv: [f32; 3], rng: &mut R) -> [u8; 3] {
        let mut noisy = yuv;
        if self.luma_noise > 0.0 {
            noisy[0] += self.luma_noise * standard_normal_approximation(rng.next_u64(), 16);
        }
        if self.chroma_noise > 0.0 {
            let bits = rng.next_u64();
            noisy[1] += self.chroma_noise * standard_normal_approximation(bits, 8);
            noisy[2] += self.chroma_noise * standard_normal_approximation(bits >> 32, 8);
        }
        // Round half up; the clamp first keeps the value non-negative so truncation rounds.
        noisy.map(|channel| (channel.clamp(0.0, 255.0) + 0.5) as u8)
    }
}

/// A zero-mean, unit-variance, nearly normal number from the low `4 * lane_bits` bits of `bits`:
/// the sum of four uniforms of `lane_bits` bits each (Irwin-Hall), centred and scaled. Cheap enough
/// for every pixel of every frame.
#[inline]
fn standard_normal_approximation(bits: u64, lane_bits: u32) -> f32 {
    let mask = (1u64 << lane_bits) - 1;
    let sum: u64 = (0..4).map(|lane| (bits >> (lane_bits * lane)) & mask).sum();
    let lane_count = (1u64 << lane_bits) as f32;
    // Each lane, taken at the middle of its step, is uniform on (0, 1) with mean 1/2 and variance
    // (1 - 1/n^2)/12; four of them have mean 2 and variance 4/12, less a negligible 4/(12 n^2).
    let uniform_sum = (sum as f32 + 2.0) / lane_count;
    (uniform_sum - 2.0) * 3f32.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_pcg::Pcg64Mcg;

    #[test]
    fn clean_effects_leave_the_colour_alone() {
        let clean = CameraEffects::clean();
        let colour = [100.4, 60.6, 200.0];
        let shaded = clean.shade(colour, 0.1);
        assert_eq!(shaded, colour);
        assert_eq!(clean.vignetting_factor(1.0) * clean.ball_brightness(-1.0), 1.0);
        assert_eq!(clean.noisy_pixel(shaded, &mut Pcg64Mcg::seed_from_u64(1)), [100, 61, 200]);
    }

    #[test]
    fn shaded_faces_are_darker_and_less_saturated() {
        let effects = CameraEffects::default();
        let [y, u, v] = effects.shade([200.0, 60.0, 200.0], 0.0);
        assert!(y < 200.0 && u > 60.0 && u < 128.0 && v < 200.0 && v > 128.0);
        assert!(effects.vignetting_factor(1.0) < effects.vignetting_factor(0.0));
        assert!(effects.ball_brightness(1.0) > effects.ball_brightness(-1.0));
    }

    #[test]
    fn the_noise_has_zero_mean_and_the_asked_spread() {
        for lane_bits in [8, 16] {
            let mut rng = Pcg64Mcg::seed_from_u64(7);
            let samples: Vec<f32> =
                (0..20_000).map(|_| standard_normal_approximation(rng.next_u64(), lane_bits)).collect();
            let mean = samples.iter().sum::<f32>() / samples.len() as f32;
            let variance = samples.iter().map(|s| (s - mean).powi(2)).sum::<f32>() / samples.len() as f32;
            assert!(mean.abs() < 0.03 && (variance - 1.0).abs() < 0.05, "{lane_bits}: {mean} {variance}");
        }
    }
}
