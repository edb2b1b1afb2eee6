//! Which vector lookup classifies faster on this processor, the plain loads (`classify_loads`) or
//! the gathers (`classify_gather`), found once per process by timing both on a synthetic frame.
//! Both give the same colour map and marks (the tests check each against the portable lookup), so
//! the choice changes only the time taken. It is timed rather than read from the vendor because
//! gathers differ so much between processors: the test machine's AMD EPYC runs a sixteen-lane
//! gather as microcode in 17 to 27 cycles, where the plain loads take a third less time than the
//! gathers; a machine timed earlier took 8.5 cycles, where the gathers were faster.

#![cfg(target_arch = "x86_64")]

use std::sync::OnceLock;
use std::time::{Duration, Instant};

use crate::classify::MarkingLookup;
use crate::flat_marks::FlatMarks;
use crate::{TableBits, ThresholdTable, UvOrder, YuvImage};

/// Times each lookup is timed, in turn with the other; each one's least time counts.
const TIMING_ROUNDS: usize = 16;

/// The synthetic frame's size: the ERS-210 AIBO's camera image, the robot of the CMPack'02
/// report (the real ERS-7 frames are 208x160).
const TIMING_FRAME: (usize, usize) = (176, 144);

/// The vector lookups that can mark the map, the faster on this processor first (timed on the
/// first call).
pub(crate) fn lookups_fastest_first() -> [MarkingLookup; 2] {
    static ORDER: OnceLock<[MarkingLookup; 2]> = OnceLock::new();
    *ORDER.get_or_init(time_lookups)
}

/// Times both lookups on a synthetic frame and orders them by their least times.
fn time_lookups() -> [MarkingLookup; 2] {
    let (table, image) = synthetic_frame();
    let mut color_map = vec![0; image.width() * image.height()];
    let mut marks = FlatMarks::default();
    let mut least = [Some(Duration::MAX); 2];
    // One untimed round first, so that the buffers, the table and the code are warm.
    for round in 0..=TIMING_ROUNDS {
        for (lookup, least) in [MarkingLookup::Loads, MarkingLookup::Gathers].into_iter().zip(&mut least) {
            let Some(so_far) = *least else { continue };
            let start = Instant::now();
            let ran = lookup.classify_and_mark(&image, &table, UvOrder::Uv, &mut color_map, &mut marks);
            let took = start.elapsed();
            *least = ran.then_some(if round == 0 { so_far } else { so_far.min(took) });
        }
    }
    faster_first(least[0], least[1])
}

/// The two lookups ordered by the least time of each (`None` where it cannot run), the plain
/// loads first on a tie.
fn faster_first(loads: Option<Duration>, gathers: Option<Duration>) -> [MarkingLookup; 2] {
    let loads_first = match (loads, gathers) {
        (Some(loads), Some(gathers)) => loads <= gathers,
        (loads, _) => loads.is_some(),
    };
    if loads_first {
        [MarkingLookup::Loads, MarkingLookup::Gathers]
    } else {
        [MarkingLookup::Gathers, MarkingLookup::Loads]
    }
}

/// A table of CMVision's 4, 6, 6 bits with scattered classes, and a frame whose colours drift
/// across it with some noise, so that, as in camera frames, neighbouring pixels fall in nearby
/// cells and the frame uses a small part of the table (929 cells; the real ERS-7 frames use 815
/// to 1755).
fn synthetic_frame() -> (ThresholdTable, YuvImage) {
    let mut table = ThresholdTable::new(TableBits::new(4, 6, 6).expect("CMVision's bit counts"));
    for (cell, class) in table.cells_mut().iter_mut().enumerate() {
        *class = ((cell as u32).wrapping_mul(0x9e37_79b9) >> 29) as u8;
    }
    let (width, height) = TIMING_FRAME;
    let mut noise_state = 0x2545_f491_u32;
    let mut noise = || {
        noise_state = noise_state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (noise_state >> 28) as usize
    };
    let mut planes = [(); 3].map(|_| Vec::with_capacity(width * height));
    for row in 0..height {
        for column in 0..width {
            planes[0].push((40 + (column + 2 * row) % 160 + noise()) as u8);
            planes[1].push((100 + (column / 9 + row / 7) % 48 + noise()) as u8);
            planes[2].push((96 + (column / 13 + row / 5) % 56 + noise()) as u8);
        }
    }
    let [y, u, v] = planes;
    let image = YuvImage::from_planes(width, height, &y, &u, &v).expect("planes of the frame's size");
    (table, image)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_faster_lookup_comes_first_and_one_that_cannot_run_last() {
        let (fast, slow) = (Some(Duration::from_micros(10)), Some(Duration::from_micros(15)));
        assert_eq!(faster_first(fast, slow), [MarkingLookup::Loads, MarkingLookup::Gathers]);
        assert_eq!(faster_first(slow, fast), [MarkingLookup::Gathers, MarkingLookup::Loads]);
        assert_eq!(faster_first(fast, fast), [MarkingLookup::Loads, MarkingLookup::Gathers]);
        assert_eq!(faster_first(None, slow), [MarkingLookup::Gathers, MarkingLookup::Loads]);
        assert_eq!(faster_first(slow, None), [MarkingLookup::Loads, MarkingLookup::Gathers]);
    }

    #[test]
    fn the_synthetic_frame_spreads_over_many_cells_and_every_class() {
        let (table, image) = synthetic_frame();
        let mut cells = vec![false; table.cells().len()];
        let mut classes = [false; 8];
        for ((&y, &u), &v) in image.y_plane().iter().zip(image.u_plane()).zip(image.v_plane()) {
            cells[table.cell_index(y, u, v)] = true;
            classes[table.class_of(y, u, v) as usize] = true;
        }
        let used = cells.iter().filter(|&&used| used).count();
        assert!((500..5_000).contains(&used), "{used} cells used");
        assert_eq!(classes, [true; 8]);
    }

    #[test]
    fn the_order_holds_each_lookup_once_and_puts_one_this_processor_runs_first_where_either_does() {
        let order = lookups_fastest_first();
        assert_ne!(order[0], order[1]);
        assert_eq!(lookups_fastest_first(), order, "timed once");
        let (table, image) = synthetic_frame();
        let mut color_map = vec![0; image.width() * image.height()];
        let mut marks = FlatMarks::default();
        let runs = |lookup: MarkingLookup, color_map: &mut Vec<u8>, marks: &mut FlatMarks| {
            lookup.classify_and_mark(&image, &table, UvOrder::Uv, color_map, marks)
        };
        if runs(order[1], &mut color_map, &mut marks) {
            assert!(runs(order[0], &mut color_map, &mut marks), "{order:?}: the first cannot run, the second can");
        }
    }
}
