//! The sensor's noise on every pixel, read from pools drawn once: each of Y, U and V has a pool
//! of [`POOL_LEN`] noise values, each one of 256 equally likely levels of a standard normal (its
//! quantiles at the middles of 256 equal slices of probability, scaled to exactly unit variance)
//! picked by a byte of a wyrand stream, times the channel's spread. Each image row reads its
//! noise from the pools at an offset of its own, drawn from a stream seeded by one draw from the
//! caller's generator per frame; so the same seed gives the same bytes, and a pixel's noise in
//! one frame says nothing of its noise in the next. Reading a run of values costs a pixel a few
//! vector lanes' work, where drawing every value took a multiply and three table look-ups.

use std::f64::consts::PI;

use rand::Rng;

use crate::random_streams::WyRand;
use crate::render::CameraEffects;

/// How many levels the normal is drawn from: one byte's worth.
const LEVELS: usize = 256;

/// How many noise values each channel's pool holds: many more than a row's pixels, so that rows
/// at random offsets seldom share values (a power of two, to draw an offset from a few bits).
pub const POOL_LEN: usize = 1 << 15;

/// The seed of the pools' stream (the pools are the same for every renderer; the offsets are the
/// frame's own).
const POOL_SEED: u64 = 0x5EED_0FC0_FFEE;

/// The noise pools of one set of camera effects.
#[derive(Debug, Clone)]
pub struct SensorNoise {
    /// Y's noise values, then U's, then V's, each plus the half that makes truncation round.
    pools: [Vec<f32>; 3],
    silent: bool,
}

/// One frame's noise: the stream that draws each row's offset into the pools.
#[derive(Debug)]
pub struct FrameNoise<'a> {
    noise: &'a SensorNoise,
    stream: WyRand,
}

impl SensorNoise {
    /// The noise of `effects` (Y spread `luma_noise`, U and V spread `chroma_noise`).
    pub fn new(effects: &CameraEffects) -> Self {
        let levels = standard_normal_levels();
        let mut stream = WyRand::new(POOL_SEED);
        let mut pool = |spread: f32| -> Vec<f32> {
            (0..POOL_LEN).map(|_| levels[(stream.next_u64() >> 56) as usize] * spread + 0.5).collect()
        };
        Self {
            pools: [pool(effects.luma_noise), pool(effects.chroma_noise), pool(effects.chroma_noise)],
            silent: effects.luma_noise == 0.0 && effects.chroma_noise == 0.0,
        }
    }

    /// The noise of a frame, seeded by one draw from `rng` (none when there is no noise).
    pub fn frame<R: Rng + ?Sized>(&self, rng: &mut R) -> FrameNoise<'_> {
        let seed = if self.silent { 0 } else { rng.next_u64() };
        FrameNoise { noise: self, stream: WyRand::new(seed) }
    }
}

impl FrameNoise<'_> {
    /// The next row, as many pixels as `luma_factors` has: `colours` (Y, U, V, as many each) with
    /// Y times its factor (the vignetting) and each channel's noise added, quantised into `bytes`
    /// (half rounds up). The noise is read from the pools from a fresh offset, wrapping round at
    /// their end; the sums and the quantisation run over whole lists, which the compiler does in
    /// vectors (of eight with AVX2).
    pub fn noisy_row(&mut self, colours: [&[f32]; 3], luma_factors: &[f32], bytes: [&mut [u8]; 3]) {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2.
            return unsafe { self.noisy_row_with_avx2(colours, luma_factors, bytes) };
        }
        self.noisy_row_here(colours, luma_factors, bytes);
    }

    /// [`Self::noisy_row`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn noisy_row_with_avx2(&mut self, colours: [&[f32]; 3], luma_factors: &[f32], bytes: [&mut [u8]; 3]) {
        self.noisy_row_here(colours, luma_factors, bytes);
    }

    /// [`Self::noisy_row`], compiled for whatever the function it is inlined into may use.
    #[inline(always)]
    fn noisy_row_here(&mut self, colours: [&[f32]; 3], luma_factors: &[f32], bytes: [&mut [u8]; 3]) {
        let width = luma_factors.len();
        let [luma, u, v] = colours;
        let [luma_bytes, u_bytes, v_bytes] = bytes;
        let [luma_pool, u_pool, v_pool] = &self.noise.pools;
        // The top bits of a draw, which are wyrand's best.
        let mut offset = (self.stream.next_u64() >> (64 - POOL_LEN.trailing_zeros())) as usize;
        let mut start = 0;
        while start < width {
            let pixels = start..width.min(start + POOL_LEN - offset);
            let noise = offset..offset + pixels.len();
            let (luma_bytes, luma_factors) = (&mut luma_bytes[pixels.clone()], &luma_factors[pixels.clone()]);
            for (((byte, colour), factor), level) in
                luma_bytes.iter_mut().zip(&luma[pixels.clone()]).zip(luma_factors).zip(&luma_pool[noise.clone()])
            {
                *byte = truncated_byte(colour * factor + level);
            }
            quantise_sum(&u[pixels.clone()], &u_pool[noise.clone()], &mut u_bytes[pixels.clone()]);
            quantise_sum(&v[pixels.clone()], &v_pool[noise], &mut v_bytes[pixels.clone()]);
            (start, offset) = (pixels.end, 0);
        }
    }
}

/// `colours` plus `levels`, pixel by pixel, as bytes: the levels hold the half that makes
/// truncation round.
#[inline(always)]
fn quantise_sum(colours: &[f32], levels: &[f32], bytes: &mut [u8]) {
    for ((byte, colour), level) in bytes.iter_mut().zip(colours).zip(levels) {
        *byte = truncated_byte(colour + level);
    }
}

/// `value as u8` (truncation, saturating below 0 and above 255, NaN to 0) in steps the compiler
/// can do in vectors, which it cannot with the cast: clamped to 0..=255, the value plus 2^23 is
/// rounded to the nearest whole number, whose low bits the float then holds as they are; one
/// less where that rounded up.
#[inline(always)]
fn truncated_byte(value: f32) -> u8 {
    const WHOLE: f32 = 8_388_608.0;
    // Written as comparisons, not `clamp`, so that NaN goes to 0.
    let value = if value > 0.0 { value } else { 0.0 };
    let value = if value < 255.0 { value } else { 255.0 };
    let rounded = value + WHOLE;
    (rounded.to_bits() - u32::from(rounded - WHOLE > value)) as u8
}

/// The standard normal's quantiles at the middles of [`LEVELS`] equal slices of probability, in
/// increasing order, scaled so that the levels, taken as equally likely, have unit variance.
fn standard_normal_levels() -> [f32; LEVELS] {
    // The upper half: walk the density up from zero in small steps (midpoint rule), and where the
    // probability between zero and x passes a slice's middle, place the level by linear
    // interpolation within the step. The lower half mirrors it.
    const STEP: f64 = 1e-3;
    let density = |x: f64| (-x * x / 2.0).exp() / (2.0 * PI).sqrt();
    let mut upper = [0.0; LEVELS / 2];
    let (mut x, mut below_x, mut in_step) = (0.0, 0.0, 0.0);
    for (index, level) in upper.iter_mut().enumerate() {
        let wanted = (index as f64 + 0.5) / LEVELS as f64;
        while below_x < wanted {
            in_step = density(x + STEP / 2.0) * STEP;
            below_x += in_step;
            x += STEP;
        }
        *level = x - STEP * (below_x - wanted) / in_step;
    }
    let variance = upper.iter().map(|level| level * level).sum::<f64>() / upper.len() as f64;
    let scale = 1.0 / variance.sqrt();
    std::array::from_fn(|index| {
        let level = if index < LEVELS / 2 { -upper[LEVELS / 2 - 1 - index] } else { upper[index - LEVELS / 2] };
        (level * scale) as f32
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_pcg::Pcg64Mcg;

    #[test]
    fn the_levels_are_a_symmetric_unit_normal() {
        let levels = standard_normal_levels();
        assert!(levels.windows(2).all(|pair| pair[0] < pair[1]));
        assert!((0..LEVELS).all(|index| levels[index] == -levels[LEVELS - 1 - index]));
        let variance = levels.iter().map(|level| f64::from(level * level)).sum::<f64>() / LEVELS as f64;
        assert!((variance - 1.0).abs() < 1e-6, "{variance}");
        let share_within = |sigmas: f32| levels.iter().filter(|level| level.abs() < sigmas).count() as f64 / 256.0;
        assert!((share_within(1.0) - 0.6827).abs() < 0.005, "{}", share_within(1.0));
        assert!((share_within(2.0) - 0.9545).abs() < 0.005, "{}", share_within(2.0));
    }

    #[test]
    fn the_vector_friendly_quantisation_is_the_cast() {
        let values = (-2000..300_000).map(|step| step as f32 / 1024.0);
        let specials =
            [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 255.5, 256.0, 1e9, f32::MAX, f32::MIN_POSITIVE];
        for value in values.chain(specials) {
            assert_eq!(truncated_byte(value), value as u8, "{value}");
        }
    }

    #[test]
    fn without_noise_the_colour_is_only_shaded_rounded_and_clamped_and_the_generator_is_not_drawn() {
        let noise = SensorNoise::new(&CameraEffects::clean());
        let mut rng = Pcg64Mcg::seed_from_u64(1);
        let mut bytes = [[0; 2]; 3];
        let [luma, u, v] = bytes.each_mut().map(|channel| channel.as_mut_slice());
        noise.frame(&mut rng).noisy_row([&[100.4, -3.0], &[60.5, 254.6], &[300.0, 0.2]], &[1.0, 0.5], [luma, u, v]);
        assert_eq!(bytes, [[100, 0], [61, 255], [255, 0]]);
        assert_eq!(rng, Pcg64Mcg::seed_from_u64(1));
    }

    #[test]
    fn the_same_seed_gives_the_same_noise_with_the_asked_spread() {
        let noise = SensorNoise::new(&CameraEffects::default());
        let draw = |seed| {
            let mut frame = noise.frame(&mut Pcg64Mcg::seed_from_u64(seed));
            // Rows of 100 pixels, each from its own offset into the pools.
            let (colour, factors) = ([128.0; 100], [1.0; 100]);
            let mut pixels = Vec::new();
            for _ in 0..200 {
                let mut bytes = [[0; 100]; 3];
                let [luma, u, v] = bytes.each_mut().map(|channel| channel.as_mut_slice());
                frame.noisy_row([&colour, &colour, &colour], &factors, [luma, u, v]);
                pixels.extend((0..100).map(|x| bytes.map(|channel| channel[x])));
            }
            pixels
        };
        let pixels = draw(7);
        assert_eq!(pixels, draw(7));
        assert_ne!(pixels, draw(8));
        let effects = CameraEffects::default();
        for (channel, sigma) in [(0, effects.luma_noise), (1, effects.chroma_noise), (2, effects.chroma_noise)] {
            let values: Vec<f64> = pixels.iter().map(|pixel| f64::from(pixel[channel]) - 128.0).collect();
            let mean = values.iter().sum::<f64>() / values.len() as f64;
            let variance = values.iter().map(|value| (value - mean).powi(2)).sum::<f64>() / values.len() as f64;
            // Rounding to whole steps adds a twelfth of a step squared to the variance.
            let expected = f64::from(sigma * sigma) + 1.0 / 12.0;
            assert!(mean.abs() < 0.05 && (variance / expected - 1.0).abs() < 0.05, "{channel}: {mean} {variance}");
        }
    }

    #[test]
    fn rows_and_frames_take_unrelated_noise() {
        let noise = SensorNoise::new(&CameraEffects::default());
        let (colour, factors) = ([128.0; 176], [1.0; 176]);
        // Y's noise of 144 rows of one frame, as deviations from the colour.
        let frame = |seed| {
            let mut frame = noise.frame(&mut Pcg64Mcg::seed_from_u64(seed));
            (0..144)
                .map(|_| {
                    let mut bytes = [[0; 176]; 3];
                    let [luma, u, v] = bytes.each_mut().map(|channel| channel.as_mut_slice());
                    frame.noisy_row([&colour, &colour, &colour], &factors, [luma, u, v]);
                    bytes[0].map(|byte| f64::from(byte) - 128.0)
                })
                .collect::<Vec<_>>()
        };
        let correlation = |a: &[f64], b: &[f64]| {
            let dot = |p: &[f64], q: &[f64]| p.iter().zip(q).map(|(p, q)| p * q).sum::<f64>();
            dot(a, b) / (dot(a, a) * dot(b, b)).sqrt()
        };
        let (first, second) = (frame(1), frame(2));
        let flat = |rows: &[[f64; 176]]| rows.concat();
        let next_row = correlation(&flat(&first[..143]), &flat(&first[1..]));
        let next_frame = correlation(&flat(&first), &flat(&second));
        // Unrelated noise of 25,000 pixels correlates by about 1/sqrt(25,000) = 0.006.
        assert!(next_row.abs() < 0.03 && next_frame.abs() < 0.03, "rows {next_row}, frames {next_frame}");
    }
}
