//! Command-line options shared by the commands that segment images: the threshold table, its
//! colour classes, the image format and size, and the chroma band order.

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use cmpack_vision::{ColorClasses, InputFormat, ThresholdTable, UvOrder, YuvImage, read_yuv_image};

/// Image formats on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InputFormatArg {
    /// Raw planar YUV 4:4:4 (Y plane, U plane, V plane); needs --size.
    YuvPlanar,
    /// Raw packed YUYV 4:2:2; needs --size.
    Yuyv,
    /// PNG whose R, G, B channels hold Y, U, V (the AIBO tools' convention).
    YuvPng,
    /// Ordinary RGB PNG or JPEG, converted with BT.601.
    Rgb,
}

impl InputFormatArg {
    /// The format a file name suggests: `.yuv` planar, `.yuyv` packed, `.jpg`/`.jpeg` RGB, else YUV-in-PNG.
    pub fn guess(path: &Path) -> Self {
        let extension = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        match extension.as_deref() {
            Some("yuv") => Self::YuvPlanar,
            Some("yuyv") => Self::Yuyv,
            Some("jpg" | "jpeg") => Self::Rgb,
            _ => Self::YuvPng,
        }
    }

    pub fn format(self) -> InputFormat {
        match self {
            Self::YuvPlanar => InputFormat::YuvPlanar,
            Self::Yuyv => InputFormat::Yuyv,
            Self::YuvPng => InputFormat::YuvPng,
            Self::Rgb => InputFormat::Rgb,
        }
    }
}

/// Which chroma band indexes the table's U axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum UvOrderArg {
    /// The image's first chroma channel is U.
    Uv,
    /// The image's first chroma channel is V.
    Vu,
}

impl From<UvOrderArg> for UvOrder {
    fn from(order: UvOrderArg) -> Self {
        match order {
            UvOrderArg::Uv => UvOrder::Uv,
            UvOrderArg::Vu => UvOrder::Vu,
        }
    }
}

/// Which threshold table and colour classes classify the images.
#[derive(Debug, Args)]
pub struct TableArgs {
    /// CMVision threshold map (.tm, `YUV'8` or `YUV8` order).
    #[arg(long, value_name = "T.tm")]
    pub thresholds: PathBuf,
    /// CMVision colour classes (.col).
    #[arg(long, value_name = "C.col")]
    pub colors: PathBuf,
}

impl TableArgs {
    /// Reads the threshold table and the colour classes.
    pub fn read(&self) -> Result<(ThresholdTable, ColorClasses)> {
        Ok((ThresholdTable::read_tm(&self.thresholds)?, ColorClasses::read_col(&self.colors)?))
    }
}

/// How to read the images.
#[derive(Debug, Args)]
pub struct ImageInputArgs {
    /// Image format [default: from the extension: .yuv planar, .yuyv packed, .jpg/.jpeg rgb, else yuv-png].
    #[arg(long, value_enum, value_name = "F")]
    pub input_format: Option<InputFormatArg>,
    /// Image size, required for raw formats, checked for PNG/JPEG.
    #[arg(long, value_name = "WxH", value_parser = parse_size, allow_hyphen_values = true)]
    pub size: Option<(usize, usize)>,
    /// Which chroma band of the image the table calls U.
    #[arg(long, value_enum, default_value = "uv")]
    pub uv_order: UvOrderArg,
}

impl ImageInputArgs {
    /// Reads one image in the chosen (or guessed) format.
    pub fn read_image(&self, path: &Path) -> Result<YuvImage> {
        let format = self.input_format.unwrap_or_else(|| InputFormatArg::guess(path));
        Ok(read_yuv_image(path, format.format(), self.size)?)
    }

    /// Reads a list of images; the error names the one that fails.
    pub fn read_images(&self, paths: &[PathBuf]) -> Result<Vec<YuvImage>> {
        paths.iter().map(|path| self.read_image(path)).collect()
    }
}

/// Parses `WxH`, e.g. `176x144`.
pub fn parse_size(text: &str) -> Result<(usize, usize)> {
    let parse = || -> Option<(usize, usize)> {
        let (width, height) = text.split_once(['x', 'X'])?;
        Some((width.trim().parse().ok()?, height.trim().parse().ok()?))
    };
    match parse() {
        Some((width, height)) if width > 0 && height > 0 => Ok((width, height)),
        _ => bail!("expected a size like 176x144, found `{text}`"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_and_bad_ones_say_what_was_expected() {
        assert_eq!(parse_size("176x144").unwrap(), (176, 144));
        assert!(parse_size("176*144").unwrap_err().to_string().contains("like 176x144"));
        assert!(parse_size("0x144").is_err());
    }

    #[test]
    fn formats_are_guessed_from_extensions() {
        assert_eq!(InputFormatArg::guess(Path::new("a.YUV")), InputFormatArg::YuvPlanar);
        assert_eq!(InputFormatArg::guess(Path::new("a.jpeg")), InputFormatArg::Rgb);
        assert_eq!(InputFormatArg::guess(Path::new("a.png")), InputFormatArg::YuvPng);
    }
}
