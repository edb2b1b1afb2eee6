//! Figures for people, with text: PNGs drawn by plotters into a buffer with DejaVu Sans (shipped in
//! `crates/cli/fonts/` under its licence) registered as the sans-serif font, then encoded.

use std::sync::Once;

use std::path::Path;

use anyhow::{Result, anyhow};
use plotters::coord::Shift;
use plotters::prelude::{BitMapBackend, DrawingArea, DrawingBackend, IntoDrawingArea, SVGBackend};
use plotters::style::FontStyle;

use crate::output::{PNG_OR_SVG, check_picture_path};
use crate::picture::png_from_rgb;

/// DejaVu Sans, Bitstream Vera licence (`crates/cli/fonts/DejaVuSans-LICENSE.txt`).
const SANS_SERIF: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");

/// The drawing area a figure is drawn on.
pub type FigureArea<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;

/// Registers the shipped font as plotters' sans-serif, once; every bitmap figure with text needs it.
pub fn register_fonts() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        for style in [FontStyle::Normal, FontStyle::Bold] {
            // The bytes are a valid font (a test draws with them); a failure would only lose text.
            let _ = plotters::style::register_font("sans-serif", style, SANS_SERIF);
        }
    });
}

/// Draws a `width` x `height` figure on a white background with `draw`, and returns it as PNG bytes.
pub fn png_figure(width: u32, height: u32, draw: impl FnOnce(&FigureArea) -> Result<()>) -> Result<Vec<u8>> {
    register_fonts();
    let mut rgb = vec![255u8; width as usize * height as usize * 3];
    {
        let area = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        draw(&area)?;
        area.present().map_err(|error| anyhow!("drawing the figure: {error}"))?;
    }
    png_from_rgb(width as usize, height as usize, &rgb)
}

/// A figure that draws itself on any plotters backend, so that it can be written as PNG or SVG.
pub trait Figure {
    /// Draws the whole figure on `root`.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static;
}

/// Draws `figure` at `size` pixels as PNG or SVG bytes, as `path` ends in `.png` or `.svg`;
/// `option` names the output option in the error for any other name.
pub fn png_or_svg_figure(figure: &impl Figure, size: (u32, u32), path: &Path, option: &str) -> Result<Vec<u8>> {
    check_picture_path(path, option, PNG_OR_SVG)?;
    let extension = path.extension().and_then(|extension| extension.to_str()).unwrap_or_default();
    if extension.eq_ignore_ascii_case("svg") {
        register_fonts();
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
            figure.draw(&root)?;
            root.present().map_err(|error| anyhow!("drawing the figure: {error}"))?;
        }
        Ok(svg.into_bytes())
    } else {
        png_figure(size.0, size.1, |root| figure.draw(root))
    }
}

/// Turns a plotters drawing error into an error that says what was being drawn.
pub fn drawing<T, E: std::fmt::Display>(result: Result<T, E>, what: &str) -> Result<T> {
    result.map_err(|error| anyhow!("drawing {what}: {error}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::prelude::*;

    #[test]
    fn text_is_drawn_in_the_shipped_font() {
        let blank = png_figure(120, 40, |_| Ok(())).unwrap();
        let with_text = png_figure(120, 40, |area| {
            drawing(area.draw(&Text::new("cmpack", (5, 5), ("sans-serif", 20).into_font())), "text")
        })
        .unwrap();
        let decode = |png: &[u8]| image::load_from_memory(png).unwrap().to_rgb8();
        let dark = decode(&with_text).pixels().filter(|pixel| pixel.0[0] < 128).count();
        assert!(dark > 50, "{dark} dark pixels: no text was drawn");
        assert_eq!(decode(&blank).pixels().filter(|pixel| pixel.0[0] < 128).count(), 0);
    }
}
