//! Pictures for people: PNG encoding in memory, and colour maps drawn in their classes' colours.
//! Every RGB picture is tagged as RGB (the text chunk `cmpack_vision::PNG_CHANNELS_KEYWORD`), so
//! that the commands reading frames never take one of ours as a YUV frame.

use anyhow::{Context, Result};
use cmpack_vision::{ColorClasses, PNG_CHANNELS_KEYWORD, PNG_CHANNELS_RGB};

/// Encodes interleaved 8-bit RGB as PNG bytes, tagged as RGB.
pub fn png_from_rgb(width: usize, height: usize, rgb: &[u8]) -> Result<Vec<u8>> {
    encode(width, height, rgb, png::ColorType::Rgb, Some(PNG_CHANNELS_RGB))
}

/// Encodes 8-bit greyscale as PNG bytes.
pub fn png_from_gray(width: usize, height: usize, gray: &[u8]) -> Result<Vec<u8>> {
    encode(width, height, gray, png::ColorType::Grayscale, None)
}

/// Encodes 8-bit `pixels` of `color_type`, with the channels' tag when there is one.
fn encode(
    width: usize,
    height: usize,
    pixels: &[u8],
    color_type: png::ColorType,
    channels: Option<&str>,
) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width as u32, height as u32);
    encoder.set_color(color_type);
    encoder.set_depth(png::BitDepth::Eight);
    if let Some(channels) = channels {
        encoder.add_text_chunk(PNG_CHANNELS_KEYWORD.to_owned(), channels.to_owned()).context("encoding PNG")?;
    }
    let mut writer = encoder.write_header().context("encoding PNG")?;
    writer.write_image_data(pixels).context("encoding PNG")?;
    writer.finish().context("encoding PNG")?;
    Ok(bytes)
}

/// Each pixel of a colour map in its class's display colour (unknown classes black).
pub fn color_map_to_rgb(color_map: &[u8], classes: &ColorClasses) -> Vec<u8> {
    let mut palette = [[0u8; 3]; 256];
    for (index, class) in classes.iter().enumerate() {
        palette[index] = class.display_rgb;
    }
    color_map.iter().flat_map(|&class| palette[class as usize]).collect()
}

/// Two RGB images of the same size side by side.
pub fn side_by_side(width: usize, left: &[u8], right: &[u8]) -> Vec<u8> {
    left.chunks_exact(3 * width)
        .zip(right.chunks_exact(3 * width))
        .flat_map(|(l, r)| l.iter().chain(r))
        .copied()
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_vision::ColorClassSpec;

    #[test]
    fn classes_are_drawn_in_their_colours_and_pictures_sit_side_by_side() {
        let class = |rgb| ColorClassSpec { name: "c".into(), display_rgb: rgb, min_area: 1, merge_density: 0.5 };
        let classes = ColorClasses::new(vec![class([1, 2, 3]), class([9, 8, 7])]);
        assert_eq!(color_map_to_rgb(&[1, 0, 5], &classes), [9, 8, 7, 1, 2, 3, 0, 0, 0]);
        assert_eq!(side_by_side(1, &[1, 1, 1, 2, 2, 2], &[3, 3, 3, 4, 4, 4]), [1, 1, 1, 3, 3, 3, 2, 2, 2, 4, 4, 4]);
        let png = png_from_gray(2, 1, &[0, 255]).unwrap();
        assert_eq!(&png[1..4], b"PNG");
    }
}
