//! A colour-class table for rendered frames, derived from the renderer's palette and camera effects:
//! every colour the renderer can give a surface (its palette colour under every shading, vignetting
//! and ball-highlight factor, widened by the sensor noise) claims the table cells it reaches; where
//! several surfaces reach a cell, the one with a colour nearest the cell's centre takes it.

use cmpack_field::ColourClass;

use crate::render::{CameraEffects, Palette, Surface};

/// Cells along Y, U and V, as in CMVision's `.tm` files.
pub const TABLE_CELLS: [usize; 3] = [16, 64, 64];

/// How far beyond the noise-free colours a surface reaches, in standard deviations of the sensor noise.
const NOISE_MARGIN_IN_SIGMAS: f32 = 3.0;

/// Steps across each effect's range when sampling a surface's noise-free colours.
const SAMPLES_PER_EFFECT: usize = 24;

/// Index of the cell holding `(y, u, v)` in a table laid out `[y][u][v]`, v fastest.
pub fn cell_index(y: u8, u: u8, v: u8) -> usize {
    (usize::from(y >> 4) << 12) | (usize::from(u >> 2) << 6) | usize::from(v >> 2)
}

fn cell_centre(index: usize) -> [f32; 3] {
    let (y, u, v) = (index >> 12, (index >> 6) & 63, index & 63);
    [(y * 16) as f32 + 7.5, (u * 4) as f32 + 1.5, (v * 4) as f32 + 1.5]
}

/// The noise-free colours the renderer can give `surface`, sampled over the effects' ranges.
fn surface_colours(palette: &Palette, effects: &CameraEffects, surface: Surface) -> Vec<[f32; 3]> {
    let steps = SAMPLES_PER_EFFECT;
    let fraction = |step: usize| step as f32 / (steps - 1) as f32;
    let base = palette.yuv(surface);
    let lightings: Vec<f32> = if surface == Surface::Sky { vec![1.0] } else { (0..steps).map(fraction).collect() };
    let ball_normals: Vec<f32> = if surface == Surface::Orange {
        (0..steps).map(|step| 2.0 * fraction(step) - 1.0).collect()
    } else {
        vec![0.0]
    };
    let mut colours = Vec::with_capacity(lightings.len() * ball_normals.len() * steps);
    for &lighting in &lightings {
        let shaded = if surface == Surface::Sky { base } else { effects.shade(base, lighting) };
        for &normal_z in &ball_normals {
            for step in 0..steps {
                let luma = shaded[0] * effects.ball_brightness(normal_z) * effects.vignetting_factor(fraction(step));
                colours.push([luma.clamp(0.0, 255.0), shaded[1], shaded[2]]);
            }
        }
    }
    colours
}

/// The class index of every cell (`[y][u][v]`, v fastest, 16 x 64 x 64) under which the renderer's
/// frames with `palette` and `effects` segment into their label classes.
pub fn threshold_cells(palette: &Palette, effects: &CameraEffects) -> Vec<u8> {
    let cell_count = TABLE_CELLS.iter().product();
    let mut nearest = vec![f32::INFINITY; cell_count];
    let mut classes = vec![ColourClass::Background.index(); cell_count];
    let reach =
        [effects.luma_noise, effects.chroma_noise, effects.chroma_noise].map(|sigma| NOISE_MARGIN_IN_SIGMAS * sigma);
    let widths = [16.0f32, 4.0, 4.0];
    for surface in Surface::ALL {
        let class = surface.class().index();
        for colour in surface_colours(palette, effects, surface) {
            // The cells whose boxes the noise box around `colour` overlaps, per channel.
            let range = |channel: usize| {
                let low = ((colour[channel] - reach[channel]).max(0.0) / widths[channel]) as usize;
                let high = ((colour[channel] + reach[channel]).min(255.0) / widths[channel]) as usize;
                low..=high.min(TABLE_CELLS[channel] - 1)
            };
            for y in range(0) {
                for u in range(1) {
                    for v in range(2) {
                        let index = (y << 12) | (u << 6) | v;
                        let centre = cell_centre(index);
                        let distance: f32 =
                            (0..3).map(|channel| ((centre[channel] - colour[channel]) / widths[channel]).powi(2)).sum();
                        if distance < nearest[index] {
                            nearest[index] = distance;
                            classes[index] = class;
                        }
                    }
                }
            }
        }
    }
    classes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_palette_colour_falls_in_a_cell_of_its_own_class() {
        let palette = Palette::default();
        let cells = threshold_cells(&palette, &CameraEffects::default());
        for surface in Surface::ALL {
            let [y, u, v] = palette.yuv(surface).map(|channel| channel.round() as u8);
            assert_eq!(cells[cell_index(y, u, v)], surface.class().index(), "{surface:?}");
        }
    }

    #[test]
    fn the_cell_index_is_y_major_v_fastest() {
        assert_eq!(cell_index(0, 0, 4), 1);
        assert_eq!(cell_index(0, 4, 0), 64);
        assert_eq!(cell_index(16, 0, 0), 4096);
        assert_eq!(cell_index(255, 255, 255), 65535);
        assert_eq!(cell_centre(cell_index(200, 100, 50)), [199.5, 101.5, 49.5]);
    }
}
