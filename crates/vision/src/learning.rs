//! Threshold learning (the CMPack'02 report, 1.3): from labelled images, a threshold table that
//! generalises. Each labelled pixel spreads weight over the whole table, falling off as
//! `falloff^d` with the Manhattan distance `d` in cells from its own cell; weights are kept per
//! colour class; a cell takes the class with the most weight when that class's share of the cell's
//! weight is above the class's confidence, else background (which also wins where it has the most
//! weight). The kernel is separable, so the spreading is three linear passes along the axes.

use thiserror::Error;

use crate::low_level::threshold_table::{TableBits, ThresholdTable, UvOrder};
use crate::yuv_image::YuvImage;

/// The largest table learning accepts (weights are kept per class per cell).
pub const MAX_LEARNING_BITS: u8 = 20;

/// Why a learning input was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LearningError {
    /// The table would be too large to keep weights for.
    #[error("a {bits}-bit table is too large to learn (at most {MAX_LEARNING_BITS} bits)")]
    TableTooLarge {
        /// Total bits asked for.
        bits: u8,
    },
    /// The label image does not have one label per pixel.
    #[error("{labels} labels for a {width}x{height} image")]
    LabelCount {
        /// Labels given.
        labels: usize,
        /// Image width.
        width: usize,
        /// Image height.
        height: usize,
    },
    /// A label names a class the colour file does not have.
    #[error("pixel ({x}, {y}) is labelled {label}, but there are only {class_count} classes")]
    UnknownLabel {
        /// Column.
        x: usize,
        /// Row.
        y: usize,
        /// The label found.
        label: u8,
        /// Number of classes, background included.
        class_count: usize,
    },
    /// A parameter is out of range.
    #[error("{0}")]
    Parameter(String),
}

/// Per-class pixel counts in every table cell, accumulated from labelled images.
#[derive(Debug, Clone)]
pub struct ThresholdLearner {
    bits: TableBits,
    class_count: usize,
    uv_order: UvOrder,
    /// `class_count` blocks of `cell_count` counts.
    counts: Vec<f64>,
    pixels_per_class: Vec<u64>,
}

impl ThresholdLearner {
    /// A learner for tables of `bits` and `class_count` classes (background included).
    pub fn new(bits: TableBits, class_count: usize, uv_order: UvOrder) -> Result<Self, LearningError> {
        let total_bits = bits.y + bits.u + bits.v;
        if total_bits > MAX_LEARNING_BITS {
            return Err(LearningError::TableTooLarge { bits: total_bits });
        }
        if !(1..=256).contains(&class_count) {
            return Err(LearningError::Parameter(format!("{class_count} classes: expected 1 to 256")));
        }
        Ok(Self {
            bits,
            class_count,
            uv_order,
            counts: vec![0.0; class_count * bits.cell_count()],
            pixels_per_class: vec![0; class_count],
        })
    }

    /// Adds every pixel of `image` with its label (row-major class indices, 0 = background).
    pub fn add_image(&mut self, image: &YuvImage, labels: &[u8]) -> Result<(), LearningError> {
        let (width, height) = (image.width(), image.height());
        if labels.len() != width * height {
            return Err(LearningError::LabelCount { labels: labels.len(), width, height });
        }
        if let Some(index) = labels.iter().position(|&label| label as usize >= self.class_count) {
            let (x, y, label) = (index % width, index / width, labels[index]);
            return Err(LearningError::UnknownLabel { x, y, label, class_count: self.class_count });
        }
        let cell_count = self.bits.cell_count();
        let (y_plane, u_plane, v_plane) = image.planes_for(self.uv_order);
        for (((&label, &y), &u), &v) in labels.iter().zip(y_plane).zip(u_plane).zip(v_plane) {
            self.counts[label as usize * cell_count + self.bits.cell_index(y, u, v)] += 1.0;
            self.pixels_per_class[label as usize] += 1;
        }
        Ok(())
    }

    /// How many pixels of each class were added.
    pub fn pixels_per_class(&self) -> &[u64] {
        &self.pixels_per_class
    }

    /// The table: weights spread with `falloff` per cell of Manhattan distance (0 < falloff < 1), and
    /// `confidence[c]` the share of a cell's weight class `c` needs (missing entries count as 0.5).
    pub fn learn(&self, falloff: f64, confidence: &[f64]) -> Result<ThresholdTable, LearningError> {
        if !(falloff > 0.0 && falloff < 1.0) {
            return Err(LearningError::Parameter(format!("falloff {falloff}: expected a number between 0 and 1")));
        }
        let cell_count = self.bits.cell_count();
        let mut weights = self.counts.clone();
        for class_weights in weights.chunks_exact_mut(cell_count) {
            spread_exponentially(class_weights, self.bits, falloff);
        }
        let mut table = ThresholdTable::new(self.bits);
        for (cell, class) in table.cells_mut().iter_mut().enumerate() {
            let weight_of = |class: usize| weights[class * cell_count + cell];
            let total: f64 = (0..self.class_count).map(weight_of).sum();
            let best = (1..self.class_count)
                .fold(0, |best, class| if weight_of(class) > weight_of(best) { class } else { best });
            let needed = confidence.get(best).copied().unwrap_or(DEFAULT_CONFIDENCE);
            *class = if best != 0 && weight_of(best) > needed * total { best as u8 } else { 0 };
        }
        Ok(table)
    }
}

/// The confidence a class needs when none is given.
pub const DEFAULT_CONFIDENCE: f64 = 0.5;

/// The default weight ratio per cell of distance. Small values make each cell follow its nearest
/// labelled cells (on the real AIBO frames, 0.1 generalises best among 0.05 to 0.85 but for 0.05).
pub const DEFAULT_FALLOFF: f64 = 0.1;

/// Replaces `cells` (a `[y][u][v]` table of weights) with `sum over c of cells[c] * falloff^d(c, cell)`,
/// `d` the Manhattan distance in cells: one exponential pass per axis.
pub fn spread_exponentially(cells: &mut [f64], bits: TableBits, falloff: f64) {
    let (u_size, v_size) = (1usize << bits.u, 1usize << bits.v);
    let y_size = 1usize << bits.y;
    let mut line = Vec::new();
    for (length, stride) in [(v_size, 1), (u_size, v_size), (y_size, u_size * v_size)] {
        for first in (0..cells.len()).filter(|cell| (cell / stride) % length == 0) {
            line.clear();
            line.extend((0..length).map(|step| cells[first + step * stride]));
            spread_line(&mut line, falloff);
            for (step, &value) in line.iter().enumerate() {
                cells[first + step * stride] = value;
            }
        }
    }
}

/// `line[i] <- sum over j of line[j] * falloff^|i - j|`, by a forward and a backward recursion.
fn spread_line(line: &mut [f64], falloff: f64) {
    let mut forward = 0.0;
    let mut from_left = Vec::with_capacity(line.len());
    for &value in line.iter() {
        forward = value + falloff * forward;
        from_left.push(forward);
    }
    let mut backward = 0.0;
    for (value, left) in line.iter_mut().zip(from_left).rev() {
        let own = *value;
        backward = own + falloff * backward;
        *value = left + backward - own;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn naive_spread(cells: &[f64], bits: TableBits, falloff: f64) -> Vec<f64> {
        let coordinates = |cell: usize| {
            let (u_size, v_size) = (1usize << bits.u, 1usize << bits.v);
            (cell / (u_size * v_size), cell / v_size % u_size, cell % v_size)
        };
        (0..cells.len())
            .map(|target| {
                let (ty, tu, tv) = coordinates(target);
                cells
                    .iter()
                    .enumerate()
                    .map(|(source, &weight)| {
                        let (sy, su, sv) = coordinates(source);
                        let distance = ty.abs_diff(sy) + tu.abs_diff(su) + tv.abs_diff(sv);
                        weight * falloff.powi(distance as i32)
                    })
                    .sum()
            })
            .collect()
    }

    proptest! {
        #[test]
        fn separable_passes_equal_the_naive_sum(
            bits in (1u8..=3, 1u8..=3, 1u8..=3),
            seed_cells in proptest::collection::vec(0.0f64..5.0, 512),
            falloff in 0.05f64..0.95,
        ) {
            let bits = TableBits::new(bits.0, bits.1, bits.2).unwrap();
            let cells: Vec<f64> = seed_cells[..bits.cell_count()].to_vec();
            let mut spread = cells.clone();
            spread_exponentially(&mut spread, bits, falloff);
            for (fast, slow) in spread.iter().zip(naive_spread(&cells, bits, falloff)) {
                prop_assert!((fast - slow).abs() <= 1e-9 * slow.max(1.0), "{fast} vs {slow}");
            }
        }
    }

    fn image_of(values: &[[u8; 3]]) -> YuvImage {
        let plane = |c: usize| values.iter().map(|value| value[c]).collect::<Vec<u8>>();
        YuvImage::from_planes(values.len(), 1, &plane(0), &plane(1), &plane(2)).unwrap()
    }

    #[test]
    fn disjoint_clusters_of_one_class_are_both_learned_and_the_gap_stays_background() {
        let bits = TableBits::default();
        let mut learner = ThresholdLearner::new(bits, 3, UvOrder::Uv).unwrap();
        // Class 1 at two far-apart colours, background in between, class 2 elsewhere.
        let pixels = [[40, 40, 40], [200, 200, 200], [120, 120, 120], [120, 30, 220]];
        learner.add_image(&image_of(&pixels), &[1, 1, 0, 2]).unwrap();
        let table = learner.learn(0.5, &[]).unwrap();
        assert_eq!(table.class_of(40, 40, 40), 1);
        assert_eq!(table.class_of(44, 44, 36), 1, "generalises to neighbouring cells");
        assert_eq!(table.class_of(200, 200, 200), 1);
        assert_eq!(table.class_of(120, 120, 120), 0, "background wins where it has the most weight");
        assert_eq!(table.class_of(120, 30, 220), 2);
        assert_eq!(learner.pixels_per_class(), [1, 2, 1]);
    }

    #[test]
    fn a_class_short_of_its_confidence_gives_way_to_background() {
        let bits = TableBits::default();
        let mut learner = ThresholdLearner::new(bits, 3, UvOrder::Uv).unwrap();
        // One cell, labelled 1 three times and 2 twice: class 1 has 60% of its weight.
        let pixels = [[100, 100, 100]; 5];
        learner.add_image(&image_of(&pixels), &[1, 1, 1, 2, 2]).unwrap();
        assert_eq!(learner.learn(0.3, &[0.5, 0.55]).unwrap().class_of(100, 100, 100), 1);
        assert_eq!(learner.learn(0.3, &[0.5, 0.65]).unwrap().class_of(100, 100, 100), 0);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let bits = TableBits::default();
        assert!(ThresholdLearner::new(TableBits::new(8, 8, 8).unwrap(), 3, UvOrder::Uv).is_err());
        let mut learner = ThresholdLearner::new(bits, 3, UvOrder::Uv).unwrap();
        let image = image_of(&[[1, 2, 3], [4, 5, 6]]);
        assert_eq!(learner.add_image(&image, &[0]), Err(LearningError::LabelCount { labels: 1, width: 2, height: 1 }));
        let error = learner.add_image(&image, &[0, 7]).unwrap_err().to_string();
        assert_eq!(error, "pixel (1, 0) is labelled 7, but there are only 3 classes");
        assert!(learner.learn(1.0, &[]).is_err());
    }
}
