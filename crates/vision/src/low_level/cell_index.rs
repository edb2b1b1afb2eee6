//! A pixel's cell in the threshold table: the shifts that make its index from its Y, U and V
//! bytes, shared by the portable lookup and the vector ones.

use crate::low_level::threshold_table::TableBits;

/// Shifts that turn a pixel's Y, U, V bytes into its cell index:
/// `((y >> y_drop) << y_shift) | ((u >> u_drop) << u_shift) | (v >> v_drop)`.
#[derive(Clone, Copy)]
pub(crate) struct CellShifts {
    pub(crate) y_drop: u32,
    pub(crate) u_drop: u32,
    pub(crate) v_drop: u32,
    pub(crate) y_shift: u32,
    pub(crate) u_shift: u32,
}

impl CellShifts {
    /// The shifts of a table of `bits`.
    pub(crate) fn new(bits: TableBits) -> Self {
        let TableBits { y, u, v } = bits;
        Self {
            y_drop: 8 - y as u32,
            u_drop: 8 - u as u32,
            v_drop: 8 - v as u32,
            y_shift: (u + v) as u32,
            u_shift: v as u32,
        }
    }

    /// Number of cells the indices range over.
    pub(crate) fn cell_count(self) -> usize {
        1 << (self.y_shift + 8 - self.y_drop)
    }

    #[inline(always)]
    pub(crate) fn cell_index(self, y: u8, u: u8, v: u8) -> usize {
        ((y as usize >> self.y_drop) << self.y_shift)
            | ((u as usize >> self.u_drop) << self.u_shift)
            | (v as usize >> self.v_drop)
    }

    /// The same index in 16 bits, for tables of at most 2^16 cells.
    #[inline(always)]
    pub(crate) fn cell_index_u16(self, y: u8, u: u8, v: u8) -> u16 {
        ((y as u16 >> self.y_drop) << self.y_shift)
            | ((u as u16 >> self.u_drop) << self.u_shift)
            | (v as u16 >> self.v_drop)
    }
}

/// Checks what the vector lookups rely on: planes as long as the colour map, and at least
/// `cells_needed` bytes of cells.
#[cfg(target_arch = "x86_64")]
pub(crate) fn check_lookup_arguments(
    (y_plane, u_plane, v_plane): (&[u8], &[u8], &[u8]),
    cells: &[u8],
    cells_needed: usize,
    color_map: &[u8],
) {
    let pixel_count = color_map.len();
    assert!(y_plane.len() == pixel_count && u_plane.len() == pixel_count && v_plane.len() == pixel_count);
    assert!(cells.len() >= cells_needed);
}
