//! A threshold table and colour classes for rendered frames, derived from the renderer's palette and
//! camera effects: every colour the renderer can give a surface (its palette colour under every
//! shading, vignetting and ball-highlight factor, widened by the sensor noise) claims the table cells
//! it reaches; where several surfaces reach a cell, the one with a colour nearest the cell's centre
//! takes it. The files shipped in `config/vision/` are what these functions make from the defaults.

use cmpack_field::FieldColor;
use cmpack_vision::{ColorClassSpec, ColorClasses, TableBits, ThresholdTable};

use crate::render::{CameraEffects, Palette, Surface};

/// How far beyond the noise-free colours a surface reaches, in standard deviations of the sensor noise.
const NOISE_MARGIN_IN_SIGMAS: f32 = 3.0;

/// Steps across each effect's range when sampling a surface's noise-free colours.
const SAMPLES_PER_EFFECT: usize = 24;

/// Smallest region, in pixels, that segmentation of rendered frames keeps.
pub const RENDERED_MIN_AREA: u32 = 4;

/// Density above which two regions of one class merge, for rendered frames.
pub const RENDERED_MERGE_DENSITY: f64 = 0.75;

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

/// The threshold table (CMVision's 4, 6, 6 bits) under which frames rendered with `palette` and
/// `effects` segment into their label classes (class indices as [`FieldColor::index`]).
pub fn rendered_threshold_table(palette: &Palette, effects: &CameraEffects) -> ThresholdTable {
    let bits = TableBits::default();
    let mut table = ThresholdTable::new(bits);
    let channel_bits = [bits.y, bits.u, bits.v];
    let widths = channel_bits.map(|bits| f32::from(1u16 << (8 - bits)));
    let counts = channel_bits.map(|bits| 1usize << bits);
    let reach =
        [effects.luma_noise, effects.chroma_noise, effects.chroma_noise].map(|sigma| NOISE_MARGIN_IN_SIGMAS * sigma);
    let mut nearest = vec![f32::INFINITY; bits.cell_count()];
    for surface in Surface::ALL {
        let class = surface.class().index();
        for colour in surface_colours(palette, effects, surface) {
            // The cells, per channel, that the noise box around `colour` overlaps.
            let range = |channel: usize| {
                let low = ((colour[channel] - reach[channel]).max(0.0) / widths[channel]) as usize;
                let high = ((colour[channel] + reach[channel]).min(255.0) / widths[channel]) as usize;
                low..=high.min(counts[channel] - 1)
            };
            for y in range(0) {
                for u in range(1) {
                    for v in range(2) {
                        let cell = [y, u, v];
                        let distance: f32 = (0..3)
                            .map(|channel| {
                                let centre = (cell[channel] as f32 + 0.5) * widths[channel] - 0.5;
                                ((centre - colour[channel]) / widths[channel]).powi(2)
                            })
                            .sum();
                        let index = (y * counts[1] + u) * counts[2] + v;
                        if distance < nearest[index] {
                            nearest[index] = distance;
                            table.cells_mut()[index] = class;
                        }
                    }
                }
            }
        }
    }
    table
}

/// The colour classes of [`rendered_threshold_table`], in [`FieldColor`] order, drawn in palette colours.
pub fn rendered_colour_classes(palette: &Palette) -> ColorClasses {
    ColorClasses::new(
        FieldColor::ALL
            .iter()
            .map(|class| ColorClassSpec {
                name: class.name().to_owned(),
                display_rgb: palette.rgb(Surface::painted(*class)),
                min_area: RENDERED_MIN_AREA,
                merge_density: RENDERED_MERGE_DENSITY,
            })
            .collect(),
    )
}

/// `classes` as the text of a CMVision `.col` file: `index (r g b) "name" min_area merge_density`.
pub fn colour_class_file_text(classes: &ColorClasses) -> String {
    classes
        .iter()
        .enumerate()
        .map(|(index, class)| {
            let [r, g, b] = class.display_rgb;
            format!("{index} ({r} {g} {b}) \"{}\" {} {:.2}\n", class.name, class.min_area, class.merge_density)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn every_palette_colour_falls_in_a_cell_of_its_own_class() {
        let palette = Palette::default();
        let table = rendered_threshold_table(&palette, &CameraEffects::default());
        for surface in Surface::ALL {
            let [y, u, v] = palette.yuv(surface).map(|channel| channel as u8);
            assert_eq!(table.class_of(y, u, v), surface.class().index(), "{surface:?}");
        }
    }

    #[test]
    fn the_class_file_text_reads_back_as_the_same_classes() {
        let classes = rendered_colour_classes(&Palette::default());
        let parsed = ColorClasses::parse_col(&colour_class_file_text(&classes), Path::new("rendered.col")).unwrap();
        assert_eq!(parsed, classes);
        assert_eq!(parsed.index_of("orange"), Some(FieldColor::Orange.index()));
    }
}
