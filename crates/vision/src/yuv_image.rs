//! A YUV 4:4:4 image held as three planes, the form every input is converted to at the edge,
//! and the BT.601 conversions to and from RGB.

use crate::low_level::threshold_table::UvOrder;
use crate::plane::Plane;

/// A planar YUV 4:4:4 image, rows top to bottom, `width * height` bytes per plane, each plane
/// starting on a 64-byte cache line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct YuvImage {
    width: usize,
    height: usize,
    y: Plane,
    u: Plane,
    v: Plane,
}

/// The largest width or height the run encoding can hold.
pub const MAX_IMAGE_SIDE: usize = u16::MAX as usize;

impl YuvImage {
    /// An image from copies of three planes, or a message when the sizes disagree or exceed
    /// [`MAX_IMAGE_SIDE`].
    pub fn from_planes(width: usize, height: usize, y: &[u8], u: &[u8], v: &[u8]) -> Result<Self, String> {
        let pixels = Self::pixels_of(width, height)?;
        for (name, plane) in [("Y", y), ("U", u), ("V", v)] {
            if plane.len() != pixels {
                return Err(format!("{name} plane has {} bytes, a {width}x{height} image needs {pixels}", plane.len()));
            }
        }
        Ok(Self { width, height, y: Plane::from_bytes(y), u: Plane::from_bytes(u), v: Plane::from_bytes(v) })
    }

    /// The pixels of an image of `width` by `height`, or a message when either side is outside
    /// 1..=[`MAX_IMAGE_SIDE`].
    fn pixels_of(width: usize, height: usize) -> Result<usize, String> {
        if width == 0 || height == 0 || width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
            return Err(format!("image size {width}x{height} is outside 1x1..{MAX_IMAGE_SIDE}x{MAX_IMAGE_SIDE}"));
        }
        Ok(width * height)
    }

    /// An image of `width` by `height` whose three planes `fill` writes.
    fn filled(width: usize, height: usize, fill: impl FnOnce([&mut [u8]; 3])) -> Result<Self, String> {
        let pixels = Self::pixels_of(width, height)?;
        let [mut y, mut u, mut v] = [(); 3].map(|()| Plane::zeroed(pixels));
        fill([y.bytes_mut(), u.bytes_mut(), v.bytes_mut()]);
        Ok(Self { width, height, y, u, v })
    }

    /// Planar bytes: the whole Y plane, then U, then V (`3 * width * height` bytes).
    pub fn from_planar_bytes(width: usize, height: usize, bytes: &[u8]) -> Result<Self, String> {
        let pixels = width * height;
        if bytes.len() != 3 * pixels {
            return Err(format!("{} bytes, planar YUV {width}x{height} needs {}", bytes.len(), 3 * pixels));
        }
        let (y, chroma) = bytes.split_at(pixels);
        let (u, v) = chroma.split_at(pixels);
        Self::from_planes(width, height, y, u, v)
    }

    /// Packed YUYV 4:2:2 bytes (`Y0 U Y1 V` per pixel pair); each chroma sample serves both pixels.
    pub fn from_yuyv(width: usize, height: usize, bytes: &[u8]) -> Result<Self, String> {
        if !width.is_multiple_of(2) {
            return Err(format!("YUYV needs an even width, found {width}"));
        }
        if bytes.len() != 2 * width * height {
            return Err(format!("{} bytes, YUYV {width}x{height} needs {}", bytes.len(), 2 * width * height));
        }
        Self::filled(width, height, |[y, u, v]| {
            let planes = y.chunks_exact_mut(2).zip(u.chunks_exact_mut(2)).zip(v.chunks_exact_mut(2));
            for (pair, ((y, u), v)) in bytes.chunks_exact(4).zip(planes) {
                y.copy_from_slice(&[pair[0], pair[2]]);
                u.fill(pair[1]);
                v.fill(pair[3]);
            }
        })
    }

    /// Interleaved `Y U V` triples per pixel (a PNG whose R, G, B hold Y, U, V).
    pub fn from_interleaved_yuv(width: usize, height: usize, bytes: &[u8]) -> Result<Self, String> {
        Self::from_interleaved(width, height, bytes, |[y, u, v]| [y, u, v])
    }

    /// Interleaved RGB triples converted with full-range BT.601.
    pub fn from_rgb(width: usize, height: usize, bytes: &[u8]) -> Result<Self, String> {
        Self::from_interleaved(width, height, bytes, rgb_to_yuv)
    }

    fn from_interleaved(
        width: usize,
        height: usize,
        bytes: &[u8],
        to_yuv: impl Fn([u8; 3]) -> [u8; 3],
    ) -> Result<Self, String> {
        if bytes.len() != 3 * width * height {
            return Err(format!(
                "{} bytes, {width}x{height} with 3 channels needs {}",
                bytes.len(),
                3 * width * height
            ));
        }
        Self::filled(width, height, |[y, u, v]| {
            for (pixel, ((y, u), v)) in bytes.chunks_exact(3).zip(y.iter_mut().zip(u.iter_mut()).zip(v.iter_mut())) {
                [*y, *u, *v] = to_yuv([pixel[0], pixel[1], pixel[2]]);
            }
        })
    }

    /// An all-zero image of `width` by `height`, to be drawn into through [`Self::planes_mut`], or
    /// a message when a side is outside 1..=[`MAX_IMAGE_SIDE`].
    pub fn zeroed(width: usize, height: usize) -> Result<Self, String> {
        Self::filled(width, height, |_| {})
    }

    /// The Y, U and V planes to write, row by row.
    pub fn planes_mut(&mut self) -> [&mut [u8]; 3] {
        [self.y.bytes_mut(), self.u.bytes_mut(), self.v.bytes_mut()]
    }

    /// Width in pixels.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> usize {
        self.height
    }

    /// The Y plane.
    pub fn y_plane(&self) -> &[u8] {
        self.y.bytes()
    }

    /// The U plane.
    pub fn u_plane(&self) -> &[u8] {
        self.u.bytes()
    }

    /// The V plane.
    pub fn v_plane(&self) -> &[u8] {
        self.v.bytes()
    }

    /// The Y plane and the two chroma planes in the order a threshold table indexes them: the
    /// planes the table calls U and V.
    pub fn planes_for(&self, uv_order: UvOrder) -> (&[u8], &[u8], &[u8]) {
        match uv_order {
            UvOrder::Uv => (self.y.bytes(), self.u.bytes(), self.v.bytes()),
            UvOrder::Vu => (self.y.bytes(), self.v.bytes(), self.u.bytes()),
        }
    }

    /// The image with its two chroma planes exchanged.
    pub fn with_chroma_swapped(self) -> Self {
        Self { u: self.v, v: self.u, ..self }
    }

    /// The `(y, u, v)` value at a pixel.
    pub fn pixel(&self, x: usize, y: usize) -> [u8; 3] {
        let index = y * self.width + x;
        [self.y.bytes()[index], self.u.bytes()[index], self.v.bytes()[index]]
    }

    /// The image as interleaved RGB (BT.601, full range), for showing to people.
    pub fn to_rgb(&self) -> Vec<u8> {
        let mut rgb = Vec::with_capacity(3 * self.y.bytes().len());
        for ((&y, &u), &v) in self.y.bytes().iter().zip(self.u.bytes()).zip(self.v.bytes()) {
            rgb.extend_from_slice(&yuv_to_rgb([y, u, v]));
        }
        rgb
    }
}

fn clamp_to_byte(value: f64) -> u8 {
    value.round().clamp(0.0, 255.0) as u8
}

/// Full-range BT.601 (JFIF) RGB to YUV, chroma centred on 128.
pub fn rgb_to_yuv([r, g, b]: [u8; 3]) -> [u8; 3] {
    let (r, g, b) = (r as f64, g as f64, b as f64);
    [
        clamp_to_byte(0.299 * r + 0.587 * g + 0.114 * b),
        clamp_to_byte(128.0 - 0.168736 * r - 0.331264 * g + 0.5 * b),
        clamp_to_byte(128.0 + 0.5 * r - 0.418688 * g - 0.081312 * b),
    ]
}

/// Full-range BT.601 (JFIF) YUV to RGB, the inverse of [`rgb_to_yuv`].
pub fn yuv_to_rgb([y, u, v]: [u8; 3]) -> [u8; 3] {
    let (y, u, v) = (y as f64, u as f64 - 128.0, v as f64 - 128.0);
    [clamp_to_byte(y + 1.402 * v), clamp_to_byte(y - 0.344136 * u - 0.714136 * v), clamp_to_byte(y + 1.772 * u)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yuyv_shares_chroma_between_pixel_pairs() {
        let image = YuvImage::from_yuyv(2, 1, &[10, 20, 30, 40]).unwrap();
        assert_eq!(image.pixel(0, 0), [10, 20, 40]);
        assert_eq!(image.pixel(1, 0), [30, 20, 40]);
        assert!(YuvImage::from_yuyv(3, 1, &[0; 6]).unwrap_err().contains("even width"));
    }

    #[test]
    fn every_constructor_starts_its_planes_on_a_cache_line() {
        let (width, height) = (6, 3);
        let bytes: Vec<u8> = (0..3 * width * height).map(|index| index as u8).collect();
        let plane = &bytes[..width * height];
        let images = [
            YuvImage::from_planes(width, height, plane, plane, plane).unwrap(),
            YuvImage::from_planar_bytes(width, height, &bytes).unwrap(),
            YuvImage::from_yuyv(width, height, &bytes[..2 * width * height]).unwrap(),
            YuvImage::from_interleaved_yuv(width, height, &bytes).unwrap(),
            YuvImage::from_rgb(width, height, &bytes).unwrap().with_chroma_swapped(),
        ];
        for image in &images {
            for plane in [image.y_plane(), image.u_plane(), image.v_plane()] {
                assert_eq!((plane.len(), plane.as_ptr() as usize % 64), (width * height, 0));
            }
        }
        assert_eq!(images[3].pixel(1, 2), [39, 40, 41]);
        assert_eq!(images[0].pixel(5, 2), [17, 17, 17]);
    }

    #[test]
    fn planar_bytes_are_whole_planes_in_order() {
        let image = YuvImage::from_planar_bytes(2, 1, &[1, 2, 3, 4, 5, 6]).unwrap();
        assert_eq!(image.pixel(1, 0), [2, 4, 6]);
        assert!(YuvImage::from_planar_bytes(2, 2, &[0; 6]).unwrap_err().contains("needs 12"));
        assert_eq!(image.with_chroma_swapped().pixel(1, 0), [2, 6, 4]);
    }

    #[test]
    fn bt601_round_trips_within_rounding() {
        for rgb in [[0, 0, 0], [255, 255, 255], [235, 127, 52], [20, 200, 90], [120, 158, 208]] {
            let back = yuv_to_rgb(rgb_to_yuv(rgb));
            for (a, b) in rgb.iter().zip(back) {
                assert!((*a as i32 - b as i32).abs() <= 2, "{rgb:?} -> {back:?}");
            }
        }
        assert_eq!(rgb_to_yuv([255, 255, 255]), [255, 128, 128]);
    }
}
