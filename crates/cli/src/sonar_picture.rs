//! The visual sonar drawn on its image, like the CMPack'02 report's Figure 6: every visible scan
//! line in grey, its first stretch of clear field in green, and each object found as a dot of its
//! colour class where it meets the carpet.

use anyhow::{Result, anyhow};
use cmpack_vision::sonar::{SonarLine, SonarObjectKind};
use cmpack_vision::{ColorClasses, YuvImage};
use plotters::prelude::*;

use crate::picture::png_from_rgb;
use crate::raster_figure::{KeyEntry, KeyMark, Raster};

/// Colour of the scan lines.
const LINE_COLOUR: RGBColor = RGBColor(190, 190, 190);
/// Colour of the clear stretches.
const CLEAR_COLOUR: RGBColor = RGBColor(0, 255, 60);
/// Radius of an object's dot, in pixels of the drawing.
const OBJECT_DOT_RADIUS: i32 = 4;

/// The colour-class name whose display colour marks objects of `kind`.
fn class_name_of(kind: SonarObjectKind) -> &'static str {
    match kind {
        SonarObjectKind::Wall | SonarObjectKind::Stripe => "white",
        SonarObjectKind::Robot => "background",
        SonarObjectKind::RedRobot => "red",
        SonarObjectKind::BlueRobot => "blue",
        SonarObjectKind::Ball => "orange",
        SonarObjectKind::CyanGoal => "cyan",
        SonarObjectKind::YellowGoal => "yellow",
    }
}

/// `image` scaled up `scale` times with `lines` drawn on it, as PNG bytes.
pub fn draw_sonar_lines(image: &YuvImage, lines: &[SonarLine], classes: &ColorClasses, scale: u32) -> Result<Vec<u8>> {
    let raster = sonar_lines_raster(image, lines, classes, scale)?;
    png_from_rgb(raster.width, raster.height, &raster.rgb)
}

/// The display colour of the class that marks objects of `kind` (magenta if `classes` has none).
fn object_colour(kind: SonarObjectKind, classes: &ColorClasses) -> RGBColor {
    let [r, g, b] = classes
        .index_of(class_name_of(kind))
        .and_then(|index| classes.get(index))
        .map_or([255, 0, 255], |class| class.display_rgb);
    RGBColor(r, g, b)
}

/// The key of the drawing: the lines, the clear stretches, and a dot per kind of object.
pub fn sonar_key(classes: &ColorClasses) -> Vec<KeyEntry> {
    let mut key = vec![
        KeyEntry::new(KeyMark::Line, LINE_COLOUR, "scan line on the image"),
        KeyEntry::new(KeyMark::Line, CLEAR_COLOUR, "clear field along it"),
    ];
    for kind in SonarObjectKind::ALL {
        key.push(KeyEntry::new(
            KeyMark::Dot,
            object_colour(kind, classes),
            format!("object: {}", kind.name().replace('_', " ")),
        ));
    }
    key
}

/// `image` scaled up `scale` times with `lines` drawn on it.
pub fn sonar_lines_raster(image: &YuvImage, lines: &[SonarLine], classes: &ColorClasses, scale: u32) -> Result<Raster> {
    let (width, height) = (image.width() * scale as usize, image.height() * scale as usize);
    let source = image.to_rgb();
    let mut buffer = vec![0u8; width * height * 3];
    for (index, pixel) in buffer.chunks_exact_mut(3).enumerate() {
        let (x, y) = (index % width / scale as usize, index / width / scale as usize);
        let from = 3 * (y * image.width() + x);
        pixel.copy_from_slice(&source[from..from + 3]);
    }
    let to_drawing = |point: [f64; 2]| ((point[0] * f64::from(scale)) as i32, (point[1] * f64::from(scale)) as i32);
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (width as u32, height as u32)).into_drawing_area();
        let drawing_error = |error| anyhow!("drawing the sonar lines: {error:?}");
        for line in lines {
            let (scan, objects) = (&line.line, &line.objects);
            let ends = [scan.image_start, scan.image_end].map(|point| to_drawing([point.x, point.y]));
            root.draw(&PathElement::new(ends.to_vec(), LINE_COLOUR.stroke_width(1))).map_err(drawing_error)?;
            if let (Some(start), Some(end)) = (objects.clear_start, objects.clear_end) {
                let clear = [start, end].map(|range| scan.image_at(range)).map(|point| to_drawing([point.x, point.y]));
                root.draw(&PathElement::new(clear.to_vec(), CLEAR_COLOUR.stroke_width(2))).map_err(drawing_error)?;
            }
            for object in &objects.objects {
                let centre = to_drawing(object.image_point);
                root.draw(&Circle::new(centre, OBJECT_DOT_RADIUS, object_colour(object.kind, classes).filled()))
                    .map_err(drawing_error)?;
                root.draw(&Circle::new(centre, OBJECT_DOT_RADIUS, BLACK.stroke_width(1))).map_err(drawing_error)?;
            }
        }
        root.present().map_err(drawing_error)?;
    }
    Ok(Raster { width, height, rgb: buffer })
}
