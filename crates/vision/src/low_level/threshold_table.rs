//! The threshold table: a 3D lookup from the high bits of Y, U and V to a colour-class index,
//! read from and written to CMVision `.tm` files.

use std::path::Path;

use crate::file_error::FileError;

/// How many high bits of each channel index the table (CMVision's default is 4, 6, 6).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TableBits {
    /// Bits of Y, 1..=8.
    pub y: u8,
    /// Bits of U, 1..=8.
    pub u: u8,
    /// Bits of V, 1..=8.
    pub v: u8,
}

impl Default for TableBits {
    fn default() -> Self {
        Self { y: 4, u: 6, v: 6 }
    }
}

impl TableBits {
    /// Bit counts, or an error message when one is outside 1..=8.
    pub fn new(y: u8, u: u8, v: u8) -> Result<Self, String> {
        for (name, bits) in [("y", y), ("u", u), ("v", v)] {
            if !(1..=8).contains(&bits) {
                return Err(format!("{name} bits must be 1..=8, found {bits}"));
            }
        }
        Ok(Self { y, u, v })
    }

    /// Number of cells, `2^(y + u + v)`.
    pub fn cell_count(&self) -> usize {
        1 << (self.y + self.u + self.v)
    }

    /// The cell index of a full-resolution pixel value: its high bits, `[y][u][v]` with v fastest.
    #[inline]
    pub fn cell_index(&self, y: u8, u: u8, v: u8) -> usize {
        ((y as usize >> (8 - self.y)) << (self.u + self.v))
            | ((u as usize >> (8 - self.u)) << self.v)
            | (v as usize >> (8 - self.v))
    }
}

/// Which chroma band of the camera the table calls U. Real AIBO tools disagreed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum UvOrder {
    /// The image's first chroma plane indexes the table's U axis.
    #[default]
    Uv,
    /// The image's first chroma plane indexes the table's V axis (bands swapped).
    Vu,
}

/// Cell order of a `.tm` file body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TmCellOrder {
    /// `YUV'8`: cells `[y][u][v]`, v fastest.
    YuvPrime,
    /// `YUV8`, the older order: cells `[y][v][u]`, u fastest.
    Yuv,
}

/// Zero bytes kept after the last cell, so that a 4-byte gather at any cell index stays in bounds.
pub(crate) const GATHER_PADDING: usize = 3;

/// A colour-class index for every cell of the quantised YUV cube, stored `[y][u][v]` with v fastest.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ThresholdTable {
    bits: TableBits,
    /// `bits.cell_count()` cells, then at least [`GATHER_PADDING`] zero bytes, starting on a cache
    /// line: a gather's four-byte reads then split a line only for cells within three of a line's
    /// end, that is v cells 61 to 63 (v 244 and above). From an allocation aligned to 16 bytes,
    /// cells 29 to 31 (v 116 to 127, close to neutral chroma) could take that place: in about
    /// half the pixels of some real frames.
    lines: Vec<CacheLine>,
}

/// 64 cells, aligned as a cache line.
#[repr(C, align(64))]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct CacheLine([u8; 64]);

const _: () = assert!(size_of::<CacheLine>() == 64);

impl ThresholdTable {
    /// A table of background cells.
    pub fn new(bits: TableBits) -> Self {
        let line_count = (bits.cell_count() + GATHER_PADDING).div_ceil(64);
        Self { bits, lines: vec![CacheLine([0; 64]); line_count] }
    }

    /// The bit counts.
    pub fn bits(&self) -> TableBits {
        self.bits
    }

    /// The cells in `[y][u][v]` order, v fastest.
    pub fn cells(&self) -> &[u8] {
        &self.padded_cells()[..self.bits.cell_count()]
    }

    /// The cells followed by at least [`GATHER_PADDING`] zero bytes, from the start of a cache line.
    pub(crate) fn padded_cells(&self) -> &[u8] {
        let lines = &self.lines[..];
        // SAFETY: a line is 64 bytes and nothing else (`repr(C)` over `[u8; 64]`, size equal to
        // alignment), so the lines are `64 * len` initialised bytes.
        unsafe { std::slice::from_raw_parts(lines.as_ptr().cast(), 64 * lines.len()) }
    }

    /// Mutable cells in `[y][u][v]` order.
    pub fn cells_mut(&mut self) -> &mut [u8] {
        let cell_count = self.bits.cell_count();
        let lines = &mut self.lines[..];
        // SAFETY: as in `padded_cells`; every byte pattern is a valid line.
        let bytes: &mut [u8] = unsafe { std::slice::from_raw_parts_mut(lines.as_mut_ptr().cast(), 64 * lines.len()) };
        &mut bytes[..cell_count]
    }

    /// The cell index of a full-resolution pixel value.
    #[inline]
    pub fn cell_index(&self, y: u8, u: u8, v: u8) -> usize {
        self.bits.cell_index(y, u, v)
    }

    /// The class of a pixel value.
    #[inline]
    pub fn class_of(&self, y: u8, u: u8, v: u8) -> u8 {
        self.cells()[self.cell_index(y, u, v)]
    }

    /// Sets every cell holding an index `>= class_count` to background, as CMVision does when a
    /// table names more classes than its colour file has.
    pub fn clear_classes_from(&mut self, class_count: usize) {
        for cell in self.cells_mut() {
            if *cell as usize >= class_count {
                *cell = 0;
            }
        }
    }

    /// Reads a `.tm` file in either cell order.
    pub fn read_tm(path: &Path) -> Result<Self, FileError> {
        let bytes = std::fs::read(path).map_err(|source| FileError::Read { path: path.to_owned(), source })?;
        Self::parse_tm(&bytes, path)
    }

    /// Parses `.tm` bytes: `TMAP`, the order line (`YUV'8` or `YUV8`), the cells per axis
    /// (`16 64 64`: powers of two up to 256), then one byte per cell; bytes after the cells are ignored.
    pub fn parse_tm(bytes: &[u8], path: &Path) -> Result<Self, FileError> {
        let mut header = HeaderLines { bytes, offset: 0, line: 0, path };
        let magic = header.next_line()?;
        if magic != "TMAP" {
            return Err(header.error(format!("expected `TMAP`, found `{magic}`")));
        }
        let order = match header.next_line()? {
            "YUV'8" => TmCellOrder::YuvPrime,
            "YUV8" => TmCellOrder::Yuv,
            other => return Err(header.error(format!("expected the cell order `YUV'8` or `YUV8`, found `{other}`"))),
        };
        let sizes_line = header.next_line()?;
        let bits = parse_axis_sizes(sizes_line).map_err(|message| header.error(message))?;
        let body = &bytes[header.offset..];
        let cell_count = bits.cell_count();
        if body.len() < cell_count {
            return Err(FileError::Byte {
                path: path.to_owned(),
                offset: bytes.len(),
                message: format!("file ends after {} of the {cell_count} cells that `{sizes_line}` needs", body.len()),
            });
        }
        let mut table = Self::new(bits);
        match order {
            TmCellOrder::YuvPrime => table.cells_mut().copy_from_slice(&body[..cell_count]),
            TmCellOrder::Yuv => table.fill_from_u_fastest(&body[..cell_count]),
        }
        Ok(table)
    }

    fn fill_from_u_fastest(&mut self, body: &[u8]) {
        let (u_size, v_size) = (1usize << self.bits.u, 1usize << self.bits.v);
        for (y_cells, y_source) in
            self.cells_mut().chunks_exact_mut(u_size * v_size).zip(body.chunks_exact(u_size * v_size))
        {
            for (v, source_row) in y_source.chunks_exact(u_size).enumerate() {
                for (u, &class) in source_row.iter().enumerate() {
                    y_cells[u * v_size + v] = class;
                }
            }
        }
    }

    /// The table as a `YUV'8` `.tm` file.
    pub fn to_tm_bytes(&self) -> Vec<u8> {
        let header = format!("TMAP\nYUV'8\n{} {} {}\n", 1 << self.bits.y, 1 << self.bits.u, 1 << self.bits.v);
        let mut bytes = Vec::with_capacity(header.len() + self.cells().len());
        bytes.extend_from_slice(header.as_bytes());
        bytes.extend_from_slice(self.cells());
        bytes
    }
}

/// Reads newline-terminated ASCII header lines and reports errors by line.
struct HeaderLines<'a> {
    bytes: &'a [u8],
    offset: usize,
    line: usize,
    path: &'a Path,
}

impl<'a> HeaderLines<'a> {
    fn next_line(&mut self) -> Result<&'a str, FileError> {
        self.line += 1;
        let rest = &self.bytes[self.offset..];
        let length = rest.iter().take(64).position(|&byte| byte == b'\n').ok_or_else(|| {
            self.error("expected a short header line ending in a newline (is this a CMVision .tm file?)".to_owned())
        })?;
        self.offset += length + 1;
        std::str::from_utf8(&rest[..length])
            .map(|text| text.trim_end_matches('\r'))
            .map_err(|_| self.error("header line is not text".to_owned()))
    }

    fn error(&self, message: String) -> FileError {
        FileError::Line { path: self.path.to_owned(), line: self.line, message }
    }
}

/// `16 64 64` -> bits 4, 6, 6.
fn parse_axis_sizes(line: &str) -> Result<TableBits, String> {
    let expected = "expected three cell counts per axis like `16 64 64`, each a power of two from 2 to 256";
    let sizes: Vec<&str> = line.split_whitespace().collect();
    let [y, u, v] = sizes[..] else {
        return Err(format!("{expected}, found `{line}`"));
    };
    let bits_of = |text: &str| -> Result<u8, String> {
        match text.parse::<u32>() {
            Ok(size) if size.is_power_of_two() && (2..=256).contains(&size) => Ok(size.trailing_zeros() as u8),
            _ => Err(format!("{expected}, found `{text}`")),
        }
    };
    TableBits::new(bits_of(y)?, bits_of(u)?, bits_of(v)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tm(order: &str, sizes: &str, body: &[u8]) -> Vec<u8> {
        let mut bytes = format!("TMAP\n{order}\n{sizes}\n").into_bytes();
        bytes.extend_from_slice(body);
        bytes
    }

    #[test]
    fn cell_index_uses_the_high_bits() {
        let table = ThresholdTable::new(TableBits::default());
        assert_eq!(table.cell_index(0xff, 0xff, 0xff), 65535);
        assert_eq!(table.cell_index(0x10, 0x04, 0x08), (1 << 12) | (1 << 6) | 2);
    }

    #[test]
    fn both_cell_orders_read_to_the_same_table_and_writes_round_trip() {
        // 2 x 4 x 2 cells: y 1 bit, u 2 bits, v 1 bit.
        let yuv_prime: Vec<u8> = (0..16).collect();
        let mut u_fastest = vec![0u8; 16];
        for y in 0..2 {
            for u in 0..4 {
                for v in 0..2 {
                    u_fastest[y * 8 + v * 4 + u] = yuv_prime[y * 8 + u * 2 + v];
                }
            }
        }
        let path = Path::new("t.tm");
        let prime = ThresholdTable::parse_tm(&tm("YUV'8", "2 4 2", &yuv_prime), path).unwrap();
        let old = ThresholdTable::parse_tm(&tm("YUV8", "2 4 2", &u_fastest), path).unwrap();
        assert_eq!(prime, old);
        assert_eq!(prime.class_of(0x80, 0x40, 0x80), yuv_prime[8 + 2 + 1]);
        assert_eq!(ThresholdTable::parse_tm(&prime.to_tm_bytes(), path).unwrap(), prime);
    }

    #[test]
    fn trailing_bytes_are_tolerated_and_short_bodies_are_not() {
        let path = Path::new("t.tm");
        let mut body = vec![1u8; 8];
        body.push(9);
        assert!(ThresholdTable::parse_tm(&tm("YUV'8", "2 2 2", &body), path).is_ok());
        let error = ThresholdTable::parse_tm(&tm("YUV'8", "2 2 2", &body[..5]), path).unwrap_err().to_string();
        assert_eq!(error, "t.tm: byte 22: file ends after 5 of the 8 cells that `2 2 2` needs");
    }

    #[test]
    fn bad_headers_name_the_line() {
        let path = Path::new("t.tm");
        let cases = [
            (b"TMAQ\nYUV'8\n2 2 2\n".to_vec(), "line 1: expected `TMAP`"),
            (tm("RGB8", "2 2 2", &[0; 8]), "line 2: expected the cell order"),
            (tm("YUV'8", "2 3 2", &[0; 12]), "line 3: expected three cell counts"),
            (tm("YUV'8", "2 2", &[0; 4]), "line 3: expected three cell counts"),
            (b"TMAP".to_vec(), "line 1: expected a short header line"),
        ];
        for (bytes, expected) in cases {
            let error = ThresholdTable::parse_tm(&bytes, path).unwrap_err().to_string();
            assert!(error.contains(expected), "{error}");
        }
    }

    #[test]
    fn classes_beyond_the_colour_file_become_background() {
        let mut table = ThresholdTable::new(TableBits::new(1, 1, 1).unwrap());
        table.cells_mut().copy_from_slice(&[0, 1, 2, 3, 4, 5, 6, 7]);
        table.clear_classes_from(4);
        assert_eq!(table.cells(), &[0, 1, 2, 3, 0, 0, 0, 0]);
    }

    #[test]
    fn cells_start_on_a_cache_line_with_zero_padding_after_them() {
        for bits in [TableBits::default(), TableBits::new(1, 1, 1).unwrap(), TableBits::new(4, 5, 5).unwrap()] {
            let mut table = ThresholdTable::new(bits);
            table.cells_mut().fill(9);
            for table in [&table, &table.clone()] {
                let padded = table.padded_cells();
                assert_eq!(padded.as_ptr() as usize % 64, 0, "{bits:?}");
                assert!(padded.len() >= bits.cell_count() + GATHER_PADDING);
                assert!(padded[bits.cell_count()..].iter().all(|&byte| byte == 0), "{bits:?}");
                assert_eq!(table.cells().len(), bits.cell_count());
            }
        }
    }
}
