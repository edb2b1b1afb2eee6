//! Colour segmentation: every pixel's class from the threshold table (the report's cmap).

use crate::low_level::cell_index::CellShifts;
use crate::low_level::flat_marks::FlatMarks;
use crate::low_level::instruction_set::Kernels;
use crate::low_level::table_lookup::classify_scalar;
use crate::low_level::threshold_table::{ThresholdTable, UvOrder};
#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::tokens::{Avx512Token, runs_gathers_as_microcode};
#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::{classify_gather, classify_loads};
use crate::yuv_image::YuvImage;

/// Writes the class index of every pixel of `image` into `color_map` (row-major, one byte per pixel).
/// `color_map` must hold exactly `width * height` bytes.
pub fn classify(image: &YuvImage, table: &ThresholdTable, uv_order: UvOrder, color_map: &mut [u8]) {
    classify_with(Kernels::process_default(), image, table, uv_order, color_map);
}

/// As [`classify`], with `kernels`.
pub(crate) fn classify_with(
    kernels: Kernels,
    image: &YuvImage,
    table: &ThresholdTable,
    uv_order: UvOrder,
    color_map: &mut [u8],
) {
    assert_eq!(color_map.len(), image.width() * image.height(), "colour map size must match the image");
    let planes = image.planes_for(uv_order);
    let shifts = CellShifts::new(table.bits());
    let done = classify_vectors(kernels, planes, shifts, table, color_map);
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

/// Classifies the leading pixels that the vector lookup of `kernels` takes and returns how many;
/// none for the portable ones.
fn classify_vectors(
    kernels: Kernels,
    planes: (&[u8], &[u8], &[u8]),
    shifts: CellShifts,
    table: &ThresholdTable,
    color_map: &mut [u8],
) -> usize {
    match kernels {
        Kernels::Portable => 0,
        // Plain loads take less time than the AVX2 gathers on AMD's processors, whose gathers are
        // microcode (`docs/low-level-speed.md`).
        #[cfg(target_arch = "x86_64")]
        Kernels::Avx2(token) => classify_loads::classify_avx2(token, planes, shifts, table, color_map),
        #[cfg(target_arch = "x86_64")]
        Kernels::Avx512(token) => {
            let by_loads = MarkingLookup::in_order_of_preference()[0] == MarkingLookup::Loads;
            let loaded = by_loads.then(|| classify_loads::classify(token, planes, shifts, table.cells(), color_map));
            match loaded.flatten() {
                Some(done) => done,
                None => classify_gather::classify_avx512(token, planes, shifts, table.padded_cells(), color_map),
            }
        }
    }
}

/// As [`classify_with`], also marking the map's segment starts and same-as-above pixels into
/// `marks` where the lookup of `kernels` can mark them (the AVX-512 level, rows of 64 pixels or
/// more: the gathers as they write the map, the loads in a pass after it); returns whether it did,
/// the marks then being whole.
pub(crate) fn classify_and_mark(
    kernels: Kernels,
    image: &YuvImage,
    table: &ThresholdTable,
    uv_order: UvOrder,
    color_map: &mut [u8],
    marks: &mut FlatMarks,
) -> bool {
    assert_eq!(color_map.len(), image.width() * image.height(), "colour map size must match the image");
    #[cfg(target_arch = "x86_64")]
    if let Kernels::Avx512(token) = kernels {
        let order = MarkingLookup::in_order_of_preference();
        if order.into_iter().any(|lookup| lookup.classify_and_mark(token, image, table, uv_order, color_map, marks)) {
            return true;
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = marks;
    classify_with(kernels, image, table, uv_order, color_map);
    false
}

/// The AVX-512 lookups, which can mark the map.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum MarkingLookup {
    /// `x86::classify_loads`.
    Loads,
    /// `x86::classify_gather`.
    Gathers,
}

#[cfg(target_arch = "x86_64")]
impl MarkingLookup {
    /// Both lookups, the one to use first on this processor first: the plain loads on AMD's
    /// processors, which run a gather as microcode (there the loads took less time than the
    /// gathers), the gathers elsewhere (faster on the Intel processor timed earlier; the figures
    /// are in `docs/low-level-speed.md`). A fixed rule, so that the path does not change from run
    /// to run; both give the same map and marks.
    pub(crate) fn in_order_of_preference() -> [MarkingLookup; 2] {
        if runs_gathers_as_microcode() {
            [MarkingLookup::Loads, MarkingLookup::Gathers]
        } else {
            [MarkingLookup::Gathers, MarkingLookup::Loads]
        }
    }

    /// As [`classify_and_mark`] by this lookup alone: returns false, with nothing done, where the
    /// lookup cannot mark (rows narrower than a step; for the loads, tables of more than 2^16
    /// cells).
    pub(crate) fn classify_and_mark(
        self,
        token: Avx512Token,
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
                classify_loads::classify_and_mark(token, planes, shifts, table.cells(), color_map, width, marks)
            }
            MarkingLookup::Gathers => {
                classify_gather::classify_and_mark(token, planes, shifts, table.padded_cells(), color_map, width, marks)
            }
        };
        let Some(done) = marked else { return false };
        classify_rest(planes, shifts, table, color_map, done);
        marks.mark_rest(color_map, width, done);
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::instruction_set::{InstructionSet, each_available_kernels};
    use crate::low_level::threshold_table::TableBits;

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
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x2545_f491_4f6c_dd1d);
        for (y_bits, u_bits, v_bits) in [(4, 6, 6), (5, 6, 7), (2, 3, 1), (8, 8, 8)] {
            let table = crate::low_level::test_bytes::random_table(
                TableBits::new(y_bits, u_bits, v_bits).unwrap(),
                7,
                &mut next_byte,
            );
            for pixel_count in [1, 7, 8, 9, 63, 64, 65, 333] {
                let mut plane = || (0..pixel_count).map(|_| next_byte()).collect::<Vec<u8>>();
                let image = YuvImage::from_planes(pixel_count, 1, &plane(), &plane(), &plane()).unwrap();
                let expected: Vec<u8> = (0..pixel_count)
                    .map(|x| {
                        let [y, u, v] = image.pixel(x, 0);
                        table.class_of(y, u, v)
                    })
                    .collect();
                for kernels in each_available_kernels("classification") {
                    let mut color_map = vec![0xee; pixel_count];
                    classify_with(kernels, &image, &table, UvOrder::Uv, &mut color_map);
                    let set = kernels.instruction_set();
                    assert_eq!(color_map, expected, "{set}, bits {y_bits},{u_bits},{v_bits}, {pixel_count} pixels");
                }
            }
        }
    }

    #[test]
    fn marking_while_classifying_marks_what_the_map_holds() {
        let mut next_byte = crate::low_level::test_bytes::byte_source(0xbb67_ae85_84ca_a73b);
        let table = crate::low_level::test_bytes::random_table(TableBits::default(), 3, &mut next_byte);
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
            let expected_marks = crate::low_level::flat_marks::tests::marked_portably(&expected_map, width);
            let mut color_map = vec![0; width * height];
            for kernels in each_available_kernels("marking while classifying") {
                color_map.fill(0xee);
                let marked = classify_and_mark(kernels, &image, &table, UvOrder::Uv, &mut color_map, &mut marks);
                let set = kernels.instruction_set();
                assert_eq!(marked, set == InstructionSet::Avx512 && width >= 64, "{set}, {width} x {height}");
                assert_eq!(color_map, expected_map, "{set}, {width} x {height}");
                if marked {
                    assert_eq!(marks, expected_marks, "{set}, {width} x {height}");
                }
            }
            // Each lookup on its own, whichever this processor prefers.
            #[cfg(target_arch = "x86_64")]
            if let Some(token) = Avx512Token::detect() {
                for lookup in [MarkingLookup::Loads, MarkingLookup::Gathers] {
                    color_map.fill(0xee);
                    assert!(
                        lookup.classify_and_mark(token, &image, &table, UvOrder::Uv, &mut color_map, &mut marks),
                        "{lookup:?}"
                    );
                    let expected = (&expected_map, &expected_marks);
                    assert_eq!((&color_map, &marks), expected, "{lookup:?}, {width} x {height}");
                }
            }
        }
    }
}
