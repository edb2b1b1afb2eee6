//! The colours of the pixels exactly a few pixels outside a region's box: what the ball's histogram
//! filters (and the goal's "green beneath") look at.

use cmpack_field::FieldColor;

use crate::low_level::region::Region;
use crate::low_level::segmenter::Segmentation;
use crate::objects::view_geometry::color_at;

/// How many pixels of each colour class lie on a ring.
#[derive(Debug, Clone, PartialEq)]
pub struct ColorHistogram {
    counts: [u32; 256],
    total: u32,
}

impl Default for ColorHistogram {
    fn default() -> Self {
        Self { counts: [0; 256], total: 0 }
    }
}

impl ColorHistogram {
    /// Counts one pixel of class `color`.
    pub fn add(&mut self, color: u8) {
        self.counts[usize::from(color)] += 1;
        self.total += 1;
    }

    /// How many pixels were counted.
    pub fn total(&self) -> u32 {
        self.total
    }

    /// The fraction of the counted pixels that are of any of `classes` (0 if none were counted).
    pub fn fraction_of(&self, classes: &[FieldColor]) -> f64 {
        if self.total == 0 {
            return 0.0;
        }
        let count: u32 = classes.iter().map(|class| self.counts[usize::from(class.index())]).sum();
        f64::from(count) / f64::from(self.total)
    }

    /// The histogram of the in-image pixels on the border of `region`'s box grown by `offset` on every side.
    pub fn of_ring(segmentation: &Segmentation, region: &Region, offset: u32) -> Self {
        let offset = i64::from(offset);
        let (left, top) = (i64::from(region.x1) - offset, i64::from(region.y1) - offset);
        let (right, bottom) = (i64::from(region.x2) + offset, i64::from(region.y2) + offset);
        let mut histogram = Self::default();
        let mut count = |x: i64, y: i64| {
            if let Some(color) = color_at(segmentation, x, y) {
                histogram.add(color);
            }
        };
        for x in left..=right {
            count(x, top);
            count(x, bottom);
        }
        for y in top + 1..bottom {
            count(left, y);
            count(right, y);
        }
        histogram
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::segmentation_of;

    #[test]
    fn the_ring_three_pixels_out_counts_only_its_own_pixels() {
        let segmentation =
            segmentation_of(&["yyyyyyy", "g.....r", "g.....r", "g..o..r", "g.....r", "g.....r", "wwwwwww"]);
        let ball = segmentation.regions_of(FieldColor::Orange.index()).next().unwrap();
        let ring = ColorHistogram::of_ring(&segmentation, ball, 3);
        assert_eq!(ring.total(), 7 * 2 + 5 * 2);
        assert!((ring.fraction_of(&[FieldColor::Yellow]) - 7.0 / 24.0).abs() < 1e-12);
        assert!((ring.fraction_of(&[FieldColor::Green, FieldColor::Red]) - 10.0 / 24.0).abs() < 1e-12);
        assert_eq!(ring.fraction_of(&[FieldColor::Background]), 0.0);
        let clipped = ColorHistogram::of_ring(&segmentation, ball, 4);
        assert_eq!(clipped.total(), 0);
    }
}
