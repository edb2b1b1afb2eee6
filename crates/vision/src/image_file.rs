//! Reading camera frames from files in the formats people have: planar YUV, packed YUYV,
//! PNG whose R, G, B hold Y, U, V (EasyTrain's convention), and ordinary RGB PNG or JPEG.
//! A PNG whose text chunk [`PNG_CHANNELS_KEYWORD`] says what its channels hold is read that way,
//! whatever format was asked for: the file knows better than a guess from its name.

use std::path::Path;

use crate::file_error::FileError;
use crate::yuv_image::YuvImage;

/// The keyword of the PNG text chunk that says what a PNG's three channels hold:
/// [`PNG_CHANNELS_RGB`] or [`PNG_CHANNELS_YUV`].
pub const PNG_CHANNELS_KEYWORD: &str = "cmpack channels";

/// The [`PNG_CHANNELS_KEYWORD`] text of an ordinary picture: R, G, B.
pub const PNG_CHANNELS_RGB: &str = "RGB";

/// The [`PNG_CHANNELS_KEYWORD`] text of a frame whose R, G, B hold Y, U, V.
pub const PNG_CHANNELS_YUV: &str = "YUV";

/// How an image file's bytes are to be read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputFormat {
    /// Raw planar YUV 4:4:4: the Y plane, then U, then V; needs a size.
    YuvPlanar,
    /// Raw packed YUYV 4:2:2; needs a size.
    Yuyv,
    /// A PNG whose R, G, B channels hold Y, U, V.
    YuvPng,
    /// An ordinary RGB PNG or JPEG, converted with BT.601.
    Rgb,
}

impl InputFormat {
    /// True for raw formats that carry no size of their own.
    pub fn needs_size(self) -> bool {
        matches!(self, InputFormat::YuvPlanar | InputFormat::Yuyv)
    }
}

/// Reads an image file as `format`. `size` is required for raw formats; for PNG and JPEG it is
/// optional and, when given, must match the file.
pub fn read_yuv_image(path: &Path, format: InputFormat, size: Option<(usize, usize)>) -> Result<YuvImage, FileError> {
    let bytes = std::fs::read(path).map_err(|source| FileError::Read { path: path.to_owned(), source })?;
    decode_yuv_image(&bytes, format, size, path)
}

/// Decodes an image file's `bytes` as [`read_yuv_image`] does; `path` names the file in errors.
/// Any bytes at all can be given.
pub fn decode_yuv_image(
    bytes: &[u8],
    format: InputFormat,
    size: Option<(usize, usize)>,
    path: &Path,
) -> Result<YuvImage, FileError> {
    let content_error = |message: String| FileError::Content { path: path.to_owned(), message };
    if format.needs_size() {
        let (width, height) = size.ok_or_else(|| content_error("a raw YUV image needs its size (WxH)".to_owned()))?;
        let image = match format {
            InputFormat::YuvPlanar => YuvImage::from_planar_bytes(width, height, bytes),
            _ => YuvImage::from_yuyv(width, height, bytes),
        };
        return image.map_err(content_error);
    }
    let format = tagged_png_format(bytes).map_err(content_error)?.unwrap_or(format);
    let decoded = image::load_from_memory(bytes).map_err(|error| content_error(format!("cannot decode: {error}")))?;
    if format == InputFormat::YuvPng {
        check_yuv_channels(decoded.color()).map_err(content_error)?;
    }
    let rgb = decoded.to_rgb8();
    let (width, height) = (rgb.width() as usize, rgb.height() as usize);
    if let Some((expected_width, expected_height)) = size
        && (expected_width, expected_height) != (width, height)
    {
        return Err(content_error(format!("image is {width}x{height}, expected {expected_width}x{expected_height}")));
    }
    let image = match format {
        InputFormat::YuvPng => YuvImage::from_interleaved_yuv(width, height, rgb.as_raw()),
        _ => YuvImage::from_rgb(width, height, rgb.as_raw()),
    };
    image.map_err(content_error)
}

/// The format a PNG's [`PNG_CHANNELS_KEYWORD`] chunk names, if the bytes are a PNG with one.
fn tagged_png_format(bytes: &[u8]) -> Result<Option<InputFormat>, String> {
    const PNG_SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";
    if !bytes.starts_with(PNG_SIGNATURE) {
        return Ok(None);
    }
    let Ok(reader) = png::Decoder::new(std::io::Cursor::new(bytes)).read_info() else {
        return Ok(None); // Not decodable: the decoder proper says why.
    };
    let text = reader.info().uncompressed_latin1_text.iter().find(|chunk| chunk.keyword == PNG_CHANNELS_KEYWORD);
    match text.map(|chunk| chunk.text.as_str()) {
        None => Ok(None),
        Some(PNG_CHANNELS_RGB) => Ok(Some(InputFormat::Rgb)),
        Some(PNG_CHANNELS_YUV) => Ok(Some(InputFormat::YuvPng)),
        Some(other) => Err(format!(
            "its `{PNG_CHANNELS_KEYWORD}` text is `{other}`; expected {PNG_CHANNELS_RGB} or {PNG_CHANNELS_YUV}"
        )),
    }
}

/// Refuses pixels that cannot hold Y, U, V in three 8-bit channels (grey, 16-bit, floating
/// point), which would otherwise be taken as YUV silently: there is no one meaning to give them.
fn check_yuv_channels(color: image::ColorType) -> Result<(), String> {
    use image::ColorType;
    let described = match color {
        ColorType::Rgb8 | ColorType::Rgba8 => return Ok(()),
        ColorType::L8 => "8-bit grey",
        ColorType::La8 => "8-bit grey with alpha",
        ColorType::L16 => "16-bit grey",
        ColorType::La16 => "16-bit grey with alpha",
        ColorType::Rgb16 | ColorType::Rgba16 => "16-bit colour",
        ColorType::Rgb32F | ColorType::Rgba32F => "floating-point colour",
        _ => "pixels of an unknown kind",
    };
    Err(format!(
        "holds {described}; a YUV frame in a PNG needs three 8-bit channels holding Y, U, V \
         (read an ordinary picture as RGB instead)"
    ))
}
