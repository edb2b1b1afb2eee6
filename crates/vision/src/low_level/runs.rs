//! Runs: CMVision's flat array of horizontal same-colour stretches.

/// A horizontal run of one colour on one row. `parent` links runs into regions (a tree during
/// connection, the region's root run afterwards); `next` chains the runs of a region.
/// The layout is fixed: the vector segment loop writes runs as whole 16-byte words, and the vector
/// region extraction reads their fields from them.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Run {
    /// First column.
    pub x: u16,
    /// Row.
    pub y: u16,
    /// Number of pixels.
    pub width: u16,
    /// Colour-class index (0 = background).
    pub color: u8,
    /// Index of the parent run; a run that is its own parent is a region's root.
    pub parent: u32,
    /// Index of the region's next run, or [`NO_RUN`].
    pub next: u32,
}

/// Ends a chain of runs.
pub const NO_RUN: u32 = u32::MAX;

impl Run {
    /// One past the last column.
    #[inline]
    pub fn end(&self) -> u32 {
        self.x as u32 + self.width as u32
    }
}
