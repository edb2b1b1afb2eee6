//! Colour segmentation: every pixel's class from the threshold table (the report's cmap).

use crate::flat_marks::FlatMarks;
use crate::{TableBits, ThresholdTable, UvOrder, YuvImage};

/// Pixels whose cell indices are computed together, so that the index arithmetic vectorises.
const CHUNK: usize = 64;

/// Writes the class index of every pixel of `image` into `color_map` (row-major, one byte per pixel).
/// `color_map` must hold exactly `width * height` bytes.
pub fn classify(image: &YuvImage, table: &ThresholdTable, uv_order: UvOrder, color_map: &mut [u8]) {
    assert_eq!(color_map.len(), image.width() * image.height(), "colour map size must match the image");
    let planes = image.planes_for(uv_order);
    let shifts = CellShifts::new(table.bits());
    let done = classify_vectors(planes, shifts, table, color_map);
    classify_rest(planes, shifts, table, color_map, done);
}

/// The portable lookup of the pixels from `done`, which a vector lookup left.
fn classify_rest(
    (y, u, v): (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    table: &ThresholdTable,
    color_map: &mut [u8],
    done: usize,
) {
    classify_scalar((&y[done..], &u[done..], &v[done..]), shifts, table, &mut color_map[done..]);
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

/// Classifies the leading pixels that this processor's fastest vector lookup takes (see
/// `classify_loads`, `classify_gather` and `lookup_choice`) and returns how many; none without
/// one.
fn classify_vectors(
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    table: &ThresholdTable,
    color_map: &mut [u8],
) -> usize {
    #[cfg(target_arch = "x86_64")]
    {
        use crate::{classify_gather::GatherKernel, classify_loads};
        let by_loads = || classify_loads::classify(planes, shifts, table.cells(), color_map);
        let loads_faster = crate::lookup_choice::lookups_fastest_first()[0] == MarkingLookup::Loads;
        if let Some(done) = loads_faster.then(by_loads).flatten() {
            return done;
        }
        if let Some(kernel) = GatherKernel::available().next() {
            return kernel.classify(planes, shifts, table.padded_cells(), color_map);
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (planes, shifts, table, color_map);
    0
}

/// As [`classify`], also marking the map's segment starts and same-as-above pixels into `marks`
/// where the processor's lookup can mark them (AVX-512 VBMI, rows of 64 pixels or more: the
/// gathers as they write the map, the loads in a pass after it); returns whether it did, the
/// marks then being whole.
pub(crate) fn classify_and_mark(
    image: &YuvImage,
    table: &ThresholdTable,
    uv_order: UvOrder,
    color_map: &mut [u8],
    marks: &mut FlatMarks,
) -> bool {
    assert_eq!(color_map.len(), image.width() * image.height(), "colour map size must match the image");
    #[cfg(target_arch = "x86_64")]
    {
        let order = crate::lookup_choice::lookups_fastest_first();
        if order.into_iter().any(|lookup| lookup.classify_and_mark(image, table, uv_order, color_map, marks)) {
            return true;
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = marks;
    classify(image, table, uv_order, color_map);
    false
}

/// The vector lookups that can mark the map.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum MarkingLookup {
    /// `classify_loads`.
    Loads,
    /// `classify_gather`.
    Gathers,
}

#[cfg(target_arch = "x86_64")]
impl MarkingLookup {
    /// As [`classify_and_mark`] by this lookup alone: returns false, with nothing done, where the
    /// lookup cannot run.
    pub(crate) fn classify_and_mark(
        self,
        image: &YuvImage,
        table: &ThresholdTable,
        uv_order: UvOrder,
        color_map: &mut [u8],
        marks: &mut FlatMarks,
    ) -> bool {
        let planes = image.planes_for(uv_order);
        let shifts = CellShifts::new(table.bits());
        let width = image.width();
        let marked = match self {
            MarkingLookup::Loads => {
                crate::classify_loads::classify_and_mark(planes, shifts, table.cells(), color_map, width, marks)
            }
            MarkingLookup::Gathers => {
                crate::classify_gather::classify_and_mark(planes, shifts, table.padded_cells(), color_map, width, marks)
            }
        };
        let Some(done) = marked else { return false };
        classify_rest(planes, shifts, table, color_map, done);
        marks.mark_rest(color_map, width, done);
        true
    }
}

/// The portable lookup.
fn classify_scalar(planes: (&[u8], &[u8], &[u8]), shifts: CellShifts, table: &ThresholdTable, color_map: &mut [u8]) {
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
    fn cell_index(self, y: u8, u: u8, v: u8) -> usize {
        ((y as usize >> self.y_drop) << self.y_shift)
            | ((u as usize >> self.u_drop) << self.u_shift)
            | (v as usize >> self.v_drop)
    }

    /// The same index in 16 bits, for tables of at most 2^16 cells.
    #[inline(always)]
    fn cell_index_u16(self, y: u8, u: u8, v: u8) -> u16 {
        ((y as u16 >> self.y_drop) << self.y_shift)
            | ((u as u16 >> self.u_drop) << self.u_shift)
            | (v as u16 >> self.v_drop)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_pixel_gets_its_cell_and_the_band_order_swaps_chroma() {
        let mut table = ThresholdTable::new(TableBits::default());
        let orange = table.cell_index(200, 100, 220);
        table.cells_mut()[orange] = 4;
        let image = YuvImage::from_planes(2, 1, &[200, 200], &[100, 220], &[220, 100]).unwrap();
        let mut color_map = vec![9; 2];
        classify(&image, &table, UvOrder::Uv, &mut color_map);
        assert_eq!(color_map, [4, 0]);
        classify(&image, &table, UvOrder::Vu, &mut color_map);
        assert_eq!(color_map, [0, 4]);
    }

    #[test]
    fn every_table_size_and_image_length_agrees_with_the_cell_lookup() {
        let mut next_byte = crate::test_bytes::byte_source(0x2545_f491_4f6c_dd1d);
        for (y_bits, u_bits, v_bits) in [(4, 6, 6), (5, 6, 7), (2, 3, 1), (8, 8, 8)] {
            let table =
                crate::test_bytes::random_table(TableBits::new(y_bits, u_bits, v_bits).unwrap(), 7, &mut next_byte);
            for pixel_count in [1, 7, 8, 9, 63, 64, 65, 333] {
                let mut plane = || (0..pixel_count).map(|_| next_byte()).collect::<Vec<u8>>();
                let image = YuvImage::from_planes(pixel_count, 1, &plane(), &plane(), &plane()).unwrap();
                let mut color_map = vec![0; pixel_count];
                classify(&image, &table, UvOrder::Uv, &mut color_map);
                // The portable lookup too, which the vector kernels leave only the tails to here.
                let mut portable_map = vec![0; pixel_count];
                let planes = image.planes_for(UvOrder::Uv);
                classify_scalar(planes, CellShifts::new(table.bits()), &table, &mut portable_map);
                for (x, (&class, &portable)) in color_map.iter().zip(&portable_map).enumerate() {
                    let [y, u, v] = image.pixel(x, 0);
                    assert_eq!(class, table.class_of(y, u, v), "bits {y_bits},{u_bits},{v_bits}, pixel {x}");
                    assert_eq!(portable, class, "portable lookup, bits {y_bits},{u_bits},{v_bits}, pixel {x}");
                }
            }
        }
    }

    #[test]
    fn marking_while_classifying_marks_what_the_map_holds() {
        let mut next_byte = crate::test_bytes::byte_source(0xbb67_ae85_84ca_a73b);
        let table = crate::test_bytes::random_table(TableBits::default(), 3, &mut next_byte);
        let mut marks = FlatMarks::default();
        // Rows of one step and more, maps of whole steps and with a tail, steps across the first
        // row's end; the marks reused from map to map, wide to narrow.
        for (width, height) in [(176, 144), (640, 3), (64, 3), (65, 4), (100, 1), (1100, 2), (70, 9)] {
            // Pixels repeated one to four times, so that some neighbours share a colour.
            let mut pixels: Vec<[u8; 3]> = Vec::with_capacity(width * height);
            while pixels.len() < width * height {
                let pixel = [next_byte(), next_byte(), next_byte()];
                pixels.extend(std::iter::repeat_n(pixel, 1 + next_byte() as usize % 4));
            }
            pixels.truncate(width * height);
            let plane = |k: usize| pixels.iter().map(|pixel| pixel[k]).collect::<Vec<u8>>();
            let image = YuvImage::from_planes(width, height, &plane(0), &plane(1), &plane(2)).unwrap();
            let mut expected_map = vec![0; width * height];
            classify_scalar(image.planes_for(UvOrder::Uv), CellShifts::new(table.bits()), &table, &mut expected_map);
            let expected_marks = crate::flat_marks::tests::marked_portably(&expected_map, width);
            let mut color_map = vec![0; width * height];
            if !classify_and_mark(&image, &table, UvOrder::Uv, &mut color_map, &mut marks) {
                eprintln!("skipped: this processor has no AVX-512 VBMI");
                return;
            }
            assert_eq!((&color_map, &marks), (&expected_map, &expected_marks), "{width} x {height}");
            // Each lookup on its own, whichever this processor prefers.
            #[cfg(target_arch = "x86_64")]
            for lookup in [MarkingLookup::Loads, MarkingLookup::Gathers] {
                color_map.fill(0xee);
                assert!(
                    lookup.classify_and_mark(&image, &table, UvOrder::Uv, &mut color_map, &mut marks),
                    "{lookup:?}"
                );
                assert_eq!((&color_map, &marks), (&expected_map, &expected_marks), "{lookup:?}, {width} x {height}");
            }
        }
        // Rows narrower than a step are classified but not marked.
        let image = YuvImage::from_planes(63, 2, &[1; 126], &[2; 126], &[3; 126]).unwrap();
        let mut color_map = vec![9; 126];
        assert!(!classify_and_mark(&image, &table, UvOrder::Uv, &mut color_map, &mut marks));
        assert!(color_map.iter().all(|&class| class == table.class_of(1, 2, 3)));
    }
}
