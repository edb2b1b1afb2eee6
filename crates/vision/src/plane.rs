//! An image plane that starts on a cache line, so that the classification's vector loads of its
//! pixels (32 or 64 at a time, from pixel 0) never split a line. From the allocator, a plane's
//! bytes started 16 bytes into a line, and every second 32-byte load split one, which made the
//! classification slower.

/// Bytes a cache line holds.
const LINE: usize = 64;

/// One cache line of a plane.
#[repr(C, align(64))]
#[derive(Clone, Copy)]
struct Line([u8; LINE]);

/// The bytes of one image plane, starting on a cache line; the bytes of its last line past the
/// plane are zero.
#[derive(Clone)]
pub(crate) struct Plane {
    lines: Vec<Line>,
    len: usize,
}

impl Plane {
    /// A plane of `len` zero bytes.
    pub(crate) fn zeroed(len: usize) -> Plane {
        Plane { lines: vec![Line([0; LINE]); len.div_ceil(LINE)], len }
    }

    /// A plane holding a copy of `bytes`: zeroed, then copied over, which is three times quicker
    /// than building the lines one by one from the bytes' chunks.
    pub(crate) fn from_bytes(bytes: &[u8]) -> Plane {
        let mut plane = Plane::zeroed(bytes.len());
        plane.bytes_mut().copy_from_slice(bytes);
        plane
    }

    /// The plane's bytes.
    pub(crate) fn bytes(&self) -> &[u8] {
        // SAFETY: the lines are `LINE` bytes each with nothing between them (`repr(C)`, aligned to
        // their size), and hold at least `len` bytes.
        unsafe { std::slice::from_raw_parts(self.lines.as_ptr().cast(), self.len) }
    }

    /// The plane's bytes, to fill.
    pub(crate) fn bytes_mut(&mut self) -> &mut [u8] {
        // SAFETY: as in `bytes`, and the borrow is unique.
        unsafe { std::slice::from_raw_parts_mut(self.lines.as_mut_ptr().cast(), self.len) }
    }
}

impl PartialEq for Plane {
    fn eq(&self, other: &Plane) -> bool {
        self.bytes() == other.bytes()
    }
}

impl Eq for Plane {}

impl std::fmt::Debug for Plane {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(formatter, "Plane of {} bytes", self.len)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planes_start_on_a_line_and_hold_their_bytes() {
        for len in [0, 1, 63, 64, 65, 33_280] {
            let bytes: Vec<u8> = (0..len).map(|index| (index * 7 % 251) as u8).collect();
            let plane = Plane::from_bytes(&bytes);
            assert_eq!(plane.bytes(), &bytes[..]);
            assert_eq!(plane.bytes().as_ptr() as usize % LINE, 0, "{len} bytes");
            assert_eq!(plane, Plane::from_bytes(&bytes));
        }
        let mut plane = Plane::zeroed(3);
        plane.bytes_mut()[1] = 9;
        assert_eq!((plane.bytes(), format!("{plane:?}")), (&[0, 9, 0][..], "Plane of 3 bytes".to_string()));
    }
}
