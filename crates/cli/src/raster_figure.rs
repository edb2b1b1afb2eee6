//! Pictures made pixel by pixel (camera frames, colour maps, the radial model seen from above) set
//! in a figure for people: a title, each picture in a panel with its caption and axes, and a key
//! saying what the colours and marks mean.

use std::ops::Range;

use anyhow::{Result, bail};
use plotters::coord::Shift;
use plotters::element::BitMapElement;
use plotters::prelude::*;

use crate::figure::{FigureArea, drawing, png_figure};

/// Height of one row of the key, pixels.
const KEY_ROW: u32 = 26;
/// Space above and below the key's rows, pixels.
const KEY_PADDING: u32 = 12;
/// Space around each panel, pixels.
const MARGIN: u32 = 10;
/// Width of the y axis' labels and description, pixels.
const Y_LABEL_AREA: u32 = 58;

/// An 8-bit RGB picture, rows top first.
#[derive(Debug, Clone)]
pub struct Raster {
    /// Width, pixels.
    pub width: usize,
    /// Height, pixels.
    pub height: usize,
    /// Interleaved R, G, B bytes, `3 * width * height` of them.
    pub rgb: Vec<u8>,
}

impl Raster {
    /// The picture `factor` times larger each way, each pixel a square of `factor` x `factor`.
    pub fn scaled(&self, factor: usize) -> Self {
        let (width, height) = (self.width * factor, self.height * factor);
        Self { width, height, rgb: self.resampled(width, height) }
    }

    /// The picture stretched or shrunk to `width` x `height` by taking the nearest pixel.
    fn resampled(&self, width: usize, height: usize) -> Vec<u8> {
        let mut resampled = Vec::with_capacity(3 * width * height);
        for row in 0..height {
            let source_row = (row * self.height / height).min(self.height - 1);
            for column in 0..width {
                let source_column = (column * self.width / width).min(self.width - 1);
                let at = 3 * (source_row * self.width + source_column);
                resampled.extend_from_slice(&self.rgb[at..at + 3]);
            }
        }
        resampled
    }
}

/// The axes a panel's picture is shown against: what its left and right edges, and its bottom and
/// top edges, stand for.
#[derive(Debug, Clone)]
pub struct PanelAxes {
    /// The values at the left and right edges.
    pub x: Range<f64>,
    /// The values at the bottom and top edges (for image rows, see `rows_down`).
    pub y: Range<f64>,
    /// What the x axis measures.
    pub x_desc: String,
    /// What the y axis measures.
    pub y_desc: String,
    /// The y labels count down from the top, as image rows do.
    pub rows_down: bool,
}

impl PanelAxes {
    /// Image pixels: columns left to right, rows top to bottom, over a `width` x `height` image.
    pub fn image_pixels(width: usize, height: usize) -> Self {
        Self {
            x: 0.0..width as f64,
            y: 0.0..height as f64,
            x_desc: "image column (pixels)".to_owned(),
            y_desc: "image row (pixels)".to_owned(),
            rows_down: true,
        }
    }
}

/// One picture with its caption and axes.
#[derive(Debug, Clone)]
pub struct RasterPanel {
    /// The caption above the picture.
    pub caption: String,
    /// The picture.
    pub raster: Raster,
    /// Its axes.
    pub axes: PanelAxes,
}

/// How an entry of the key is marked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KeyMark {
    /// A short line.
    Line,
    /// A dot with a black rim.
    Dot,
    /// A filled square.
    Swatch,
    /// An empty square.
    Outline,
}

/// One entry of the key: a mark in a colour, and what it means.
#[derive(Debug, Clone)]
pub struct KeyEntry {
    /// The mark.
    pub mark: KeyMark,
    /// Its colour.
    pub colour: RGBColor,
    /// What it means.
    pub label: String,
}

impl KeyEntry {
    /// An entry of `mark` in `colour` labelled `label`.
    pub fn new(mark: KeyMark, colour: RGBColor, label: impl Into<String>) -> Self {
        Self { mark, colour, label: label.into() }
    }
}

/// A titled figure of pictures side by side, and their key below them.
#[derive(Debug, Clone)]
pub struct RasterFigure {
    /// The title over everything.
    pub title: String,
    /// The panels, left to right.
    pub panels: Vec<RasterPanel>,
    /// The key.
    pub key: Vec<KeyEntry>,
    /// Entries of the key on one row.
    pub key_columns: usize,
}

impl RasterFigure {
    /// The figure as PNG bytes, sized so that each panel shows its picture pixel for pixel (the
    /// panels' pictures are all the first one's size).
    pub fn png(&self) -> Result<Vec<u8>> {
        let Some(first) = self.panels.first() else { bail!("a figure of pictures needs a panel") };
        let (width, height) = (first.raster.width as i64, first.raster.height as i64);
        let panels = self.panels.len() as i64;
        let guess =
            ((width + 2 * MARGIN as i64 + Y_LABEL_AREA as i64) * panels, height + 200 + self.key_height() as i64);
        let (_, shown) = self.drawn(guess.0 as u32, guess.1 as u32)?;
        let fitted = (guess.0 + panels * (width - shown.0 as i64), guess.1 + height - shown.1 as i64);
        let (Ok(fitted_width), Ok(fitted_height)) = (u32::try_from(fitted.0), u32::try_from(fitted.1)) else {
            bail!("the pictures of `{}` are too large for a figure", self.title);
        };
        let (png, shown) = self.drawn(fitted_width, fitted_height)?;
        if shown != (first.raster.width, first.raster.height) {
            bail!("the figure `{}` does not fit its pictures", self.title);
        }
        Ok(png)
    }

    /// The height of the key, pixels.
    fn key_height(&self) -> u32 {
        self.key.len().div_ceil(self.key_columns.max(1)) as u32 * KEY_ROW + 2 * KEY_PADDING
    }

    /// The figure drawn at `width` x `height` pixels as PNG bytes, and the size its first panel's
    /// picture was shown at.
    fn drawn(&self, width: u32, height: u32) -> Result<(Vec<u8>, (usize, usize))> {
        if self.panels.is_empty() || self.key_columns == 0 {
            bail!("a figure of pictures needs a panel and a key of at least one column");
        }
        let broken = |raster: &Raster| {
            raster.width == 0 || raster.height == 0 || raster.rgb.len() != 3 * raster.width * raster.height
        };
        if let Some(panel) = self.panels.iter().find(|panel| broken(&panel.raster)) {
            bail!("the picture of `{}` is not a whole RGB image", panel.caption);
        }
        let key_height = self.key_height();
        let mut shown = (0, 0);
        let png = png_figure(width, height, |root| {
            drawing(root.fill(&WHITE), "the background")?;
            let below_title = drawing(root.titled(&self.title, title_font(root, &self.title)?), "the title")?;
            let (_, below_title_height) = below_title.dim_in_pixel();
            let (panels_area, key_area) = below_title.split_vertically(below_title_height.saturating_sub(key_height));
            let panel_areas = panels_area.split_evenly((1, self.panels.len()));
            for (index, (panel, area)) in self.panels.iter().zip(&panel_areas).enumerate() {
                let size = draw_panel(root, area, panel)?;
                if index == 0 {
                    shown = size;
                }
            }
            self.draw_key(&key_area)
        })?;
        Ok((png, shown))
    }

    /// The key's entries in rows of `key_columns`, in a box.
    fn draw_key<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let (width, height) = area.dim_in_pixel();
        let frame = [(8, 4), (width as i32 - 8, height as i32 - 4)];
        drawing(area.draw(&Rectangle::new(frame, RGBColor(120, 120, 120).stroke_width(1))), "the key's box")?;
        let column_width = (width as i32 - 40) / self.key_columns as i32;
        let font = ("sans-serif", 15).into_font();
        for (index, entry) in self.key.iter().enumerate() {
            let (row, column) = ((index / self.key_columns) as i32, (index % self.key_columns) as i32);
            let (x, y) = (24 + column * column_width, (KEY_PADDING + KEY_ROW / 2) as i32 + row * KEY_ROW as i32);
            draw_key_mark(area, entry, (x, y))?;
            drawing(area.draw(&Text::new(entry.label.clone(), (x + 22, y - 9), font.clone())), "the key")?;
        }
        Ok(())
    }
}

/// The title's font: 22 pixels, or smaller if the title would not fit across `root` otherwise.
fn title_font(root: &FigureArea, title: &str) -> Result<TextStyle<'static>> {
    let (width, _) = root.dim_in_pixel();
    let mut size = 22.0;
    while size > 12.0 {
        let font: TextStyle = ("sans-serif", size).into();
        let (text_width, _) = drawing(root.estimate_text_size(title, &font), "the title")?;
        if text_width + 20 <= width {
            break;
        }
        size -= 1.0;
    }
    Ok(("sans-serif", size).into())
}

/// The mark of `entry` centred at `at` (pixels of `area`).
fn draw_key_mark<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, entry: &KeyEntry, at: (i32, i32)) -> Result<()> {
    let (x, y) = at;
    let colour = entry.colour;
    let drawn = match entry.mark {
        KeyMark::Line => area.draw(&PathElement::new(vec![(x - 8, y), (x + 10, y)], colour.stroke_width(3))),
        KeyMark::Dot => area
            .draw(&Circle::new((x, y), 6, colour.filled()))
            .and_then(|()| area.draw(&Circle::new((x, y), 6, BLACK.stroke_width(1)))),
        KeyMark::Swatch => area
            .draw(&Rectangle::new([(x - 8, y - 7), (x + 8, y + 7)], colour.filled()))
            .and_then(|()| area.draw(&Rectangle::new([(x - 8, y - 7), (x + 8, y + 7)], BLACK.stroke_width(1)))),
        KeyMark::Outline => area.draw(&Rectangle::new([(x - 5, y - 8), (x + 5, y + 8)], colour.stroke_width(2))),
    };
    drawing(drawn, "a mark of the key")
}

/// One panel: its caption and axes on `area`, then its picture stretched over the plotting area,
/// drawn on `root` (whose pixels are the backend's); returns the size it was shown at.
fn draw_panel(root: &FigureArea, area: &FigureArea, panel: &RasterPanel) -> Result<(usize, usize)> {
    let axes = &panel.axes;
    // Rows counting down are drawn as negative values, labelled without their sign, so that the
    // ticks fall on round rows from 0 at the top.
    let y_range = if axes.rows_down { -axes.y.end..-axes.y.start } else { axes.y.clone() };
    let mut chart = drawing(
        ChartBuilder::on(area)
            .caption(&panel.caption, ("sans-serif", 17))
            .margin(MARGIN)
            .x_label_area_size(44)
            .y_label_area_size(Y_LABEL_AREA)
            .build_cartesian_2d(axes.x.clone(), y_range.clone()),
        "a panel",
    )?;
    let row_label = |value: &f64| tick_label(if axes.rows_down { -value } else { *value });
    drawing(
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(axes.x_desc.as_str())
            .y_desc(axes.y_desc.as_str())
            .x_label_formatter(&|value: &f64| tick_label(*value))
            .y_label_formatter(&row_label)
            .label_style(("sans-serif", 13))
            .draw(),
        "a panel's axes",
    )?;
    let (columns, rows) = chart.plotting_area().get_pixel_range();
    let (width, height) = ((columns.end - columns.start) as usize, (rows.end - rows.start) as usize);
    if width == 0 || height == 0 {
        bail!("the figure is too small for the picture of `{}`", panel.caption);
    }
    let pixels = panel.raster.resampled(width, height);
    let Some(picture) =
        BitMapElement::with_owned_buffer((columns.start, rows.start), (width as u32, height as u32), pixels)
    else {
        bail!("the picture of `{}` does not fill its panel", panel.caption);
    };
    drawing(root.draw(&picture), "a panel's picture")?;
    let outline = [(columns.start, rows.start), (columns.end - 1, rows.end - 1)];
    drawing(root.draw(&Rectangle::new(outline, BLACK.stroke_width(1))), "a panel's frame")?;
    Ok((width, height))
}

/// A tick's value, whole numbers without decimals, others with one, and never "-0".
fn tick_label(value: f64) -> String {
    let value = if value == 0.0 { 0.0 } else { value };
    if (value - value.round()).abs() < 1e-9 { format!("{value:.0}") } else { format!("{value:.1}") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pictures_are_stretched_by_the_nearest_pixel() {
        let raster = Raster { width: 2, height: 1, rgb: vec![10, 10, 10, 200, 200, 200] };
        assert_eq!(raster.resampled(4, 2), [[10u8; 6], [200; 6], [10; 6], [200; 6]].concat());
        assert_eq!(raster.scaled(2).rgb, raster.resampled(4, 2));
        assert_eq!([tick_label(-0.0), tick_label(20.0), tick_label(-0.5)], ["0", "20", "-0.5"]);
    }

    #[test]
    fn a_figure_shows_its_picture_and_refuses_a_broken_one() {
        let red = Raster { width: 4, height: 3, rgb: [200u8, 0, 0].repeat(12) };
        let panel = RasterPanel { caption: "red".to_owned(), raster: red, axes: PanelAxes::image_pixels(4, 3) };
        let key = vec![KeyEntry::new(KeyMark::Swatch, RGBColor(200, 0, 0), "red")];
        let figure = RasterFigure { title: "test".to_owned(), panels: vec![panel.clone()], key, key_columns: 2 };
        let big = RasterFigure { panels: vec![RasterPanel { raster: panel.raster.scaled(50), ..panel }], ..figure };
        let picture = image::load_from_memory(&big.png().unwrap()).unwrap().to_rgb8();
        let red_pixels = picture.pixels().filter(|pixel| pixel.0 == [200, 0, 0]).count();
        // The 200 x 150 picture is shown pixel for pixel, but for its one-pixel frame.
        assert!((198 * 148..=200 * 150).contains(&red_pixels), "{red_pixels} red pixels");
        let mut broken = big.clone();
        broken.panels[0].raster.rgb.pop();
        assert!(broken.png().unwrap_err().to_string().contains("`red`"));
    }
}
