//! The portable table lookup: a chunk of cell indices made at once (which the compiler
//! vectorises), then each class loaded from the table.

use crate::low_level::cell_index::CellShifts;
use crate::low_level::threshold_table::ThresholdTable;

/// Pixels whose cell indices are computed together, so that the index arithmetic vectorises.
const CHUNK: usize = 64;

/// The portable lookup of every pixel.
#[inline(always)]
pub(crate) fn classify_scalar(
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    table: &ThresholdTable,
    color_map: &mut [u8],
) {
    let cells = table.cells();
    if let Ok(cells) = <&[u8; 1 << 16]>::try_from(cells) {
        // CMVision's 4, 6, 6 bits: a u16 index needs no bounds check.
        classify_with_u16_indices(planes, shifts, color_map, |index| cells[index as usize]);
    } else if cells.len() < 1 << 16 {
        classify_with_u16_indices(planes, shifts, color_map, |index| cells[index as usize]);
    } else {
        for (((class, &y), &u), &v) in color_map.iter_mut().zip(planes.0).zip(planes.1).zip(planes.2) {
            *class = cells[shifts.cell_index(y, u, v)];
        }
    }
}

/// Classifies a chunk at a time: first every index of the chunk (vectorised), then the lookups.
#[inline(always)]
fn classify_with_u16_indices(
    (y_plane, u_plane, v_plane): (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    color_map: &mut [u8],
    lookup: impl Fn(u16) -> u8,
) {
    let mut indices = [0u16; CHUNK];
    let pixel_count = color_map.len();
    let whole = pixel_count - pixel_count % CHUNK;
    let chunks = color_map[..whole]
        .chunks_exact_mut(CHUNK)
        .zip(y_plane[..whole].chunks_exact(CHUNK))
        .zip(u_plane[..whole].chunks_exact(CHUNK).zip(v_plane[..whole].chunks_exact(CHUNK)));
    for ((classes, ys), (us, vs)) in chunks {
        for (((index, &y), &u), &v) in indices.iter_mut().zip(ys).zip(us).zip(vs) {
            *index = shifts.cell_index_u16(y, u, v);
        }
        for (class, &index) in classes.iter_mut().zip(&indices) {
            *class = lookup(index);
        }
    }
    let rest = color_map[whole..].iter_mut().zip(&y_plane[whole..]).zip(&u_plane[whole..]).zip(&v_plane[whole..]);
    for (((class, &y), &u), &v) in rest {
        *class = lookup(shifts.cell_index_u16(y, u, v));
    }
}
