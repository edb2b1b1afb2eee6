//! Reading what the viewer's page showed: the probe it writes into its DOM, and the field's
//! carpet and pixels in a screenshot of it.

use serde_json::Value;

use super::Run;
use cmpack_field::Field;

/// The JSON the page writes into its probe element, from a `--dump-dom` run; a page that wrote
/// none (it never drew) fails with its console.
pub fn probe(run: &Run) -> Value {
    let dom = &run.stdout;
    let start = dom.find("<pre id=\"cmpack-probe\"").expect("the probe element");
    let text = &dom[start..];
    let (open, close) = (text.find('>').unwrap() + 1, text.find("</pre>").unwrap());
    let json = ["&lt;", "&gt;", "&quot;", "&amp;"]
        .into_iter()
        .zip(["<", ">", "\"", "&"])
        .fold(text[open..close].to_owned(), |json, (reference, character)| json.replace(reference, character));
    assert!(!json.is_empty(), "the page wrote no probe: it never drew; its console: {:?}", run.console);
    serde_json::from_str(&json).unwrap()
}

/// Pixels of `screenshot` within `radius` CSS pixels of `centre` that `matches`.
pub fn count_pixels(
    screenshot: &image::RgbaImage,
    centre: [f64; 2],
    radius: f64,
    matches: impl Fn([u8; 3]) -> bool,
) -> usize {
    let mut count = 0;
    let (x0, y0) = (centre[0].round() as i64, centre[1].round() as i64);
    let reach = radius.ceil() as i64;
    for y in y0 - reach..=y0 + reach {
        for x in x0 - reach..=x0 + reach {
            let inside = ((x - x0).pow(2) + (y - y0).pow(2)) as f64 <= radius * radius;
            if inside && x >= 0 && y >= 0 && (x as u32) < screenshot.width() && (y as u32) < screenshot.height() {
                let [r, g, b, _] = screenshot.get_pixel(x as u32, y as u32).0;
                count += usize::from(matches([r, g, b]));
            }
        }
    }
    count
}

pub fn is_carpet([r, g, b]: [u8; 3]) -> bool {
    g > 110 && r < 110 && b < 110
}

/// The field's canvas on the page, as the probe gives it: left, top, right, bottom, CSS pixels.
pub fn canvas_box(shown: &Value) -> [f64; 4] {
    let at = |key: &str| shown["canvas"][key].as_f64().expect("the canvas's box");
    [at("left"), at("top"), at("left") + at("width"), at("top") + at("height")]
}

/// Where the screenshot's carpet is: its centre and pixels per metre, from the box of the green
/// pixels on the field's `canvas`. The wall drawn over the carpet's edge hides the same strip
/// `inset` on every side, so the box is `scale (length - 2 inset)` by `scale (width - 2 inset)`,
/// which gives both.
pub fn find_the_carpet(screenshot: &image::RgbaImage, field: &Field, canvas: [f64; 4]) -> ([f64; 2], f64) {
    let (mut left, mut right, mut top, mut bottom) = (u32::MAX, 0, u32::MAX, 0);
    for (x, y, pixel) in screenshot.enumerate_pixels() {
        let on_canvas =
            (canvas[0]..canvas[2]).contains(&f64::from(x)) && (canvas[1]..canvas[3]).contains(&f64::from(y));
        if on_canvas && is_carpet([pixel[0], pixel[1], pixel[2]]) {
            (left, right, top, bottom) = (left.min(x), right.max(x), top.min(y), bottom.max(y));
        }
    }
    assert!(left < right && top < bottom, "no carpet in the screenshot");
    let (across, down) = ((right - left + 1) as f64, (bottom - top + 1) as f64);
    let scale = (across - down) / (field.carpet.length - field.carpet.width);
    let inset = (field.carpet.length - across / scale) / 2.0;
    assert!((0.0..0.05).contains(&inset), "the carpet is drawn to scale: {across} x {down} px, inset {inset} m");
    ([(left + right) as f64 / 2.0 + 0.5, (top + bottom) as f64 / 2.0 + 0.5], scale)
}
