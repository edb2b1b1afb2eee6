//! A naive reference for the pipeline's regions: a 4-connected flood fill over a colour map.

use cmpack_vision::Region;

/// A region as the flood fill finds it: box, area and pixel sums, and the label of its pixels.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NaiveRegion {
    pub color: u8,
    pub x1: u16,
    pub y1: u16,
    pub x2: u16,
    pub y2: u16,
    pub area: u32,
    pub sum_x: u64,
    pub sum_y: u64,
}

/// Labels every non-background pixel with its component (in raster order of first pixel).
pub fn flood_fill(classes: &[u8], width: usize, height: usize) -> (Vec<NaiveRegion>, Vec<usize>) {
    let mut label = vec![usize::MAX; classes.len()];
    let mut regions = Vec::new();
    for seed in 0..classes.len() {
        if classes[seed] == 0 || label[seed] != usize::MAX {
            continue;
        }
        let color = classes[seed];
        let id = regions.len();
        let mut region = NaiveRegion { color, x1: u16::MAX, y1: u16::MAX, x2: 0, y2: 0, area: 0, sum_x: 0, sum_y: 0 };
        let mut stack = vec![seed];
        label[seed] = id;
        while let Some(pixel) = stack.pop() {
            let (x, y) = (pixel % width, pixel / width);
            region.x1 = region.x1.min(x as u16);
            region.y1 = region.y1.min(y as u16);
            region.x2 = region.x2.max(x as u16);
            region.y2 = region.y2.max(y as u16);
            region.area += 1;
            region.sum_x += x as u64;
            region.sum_y += y as u64;
            let mut visit = |neighbour: usize| {
                if classes[neighbour] == color && label[neighbour] == usize::MAX {
                    label[neighbour] = id;
                    stack.push(neighbour);
                }
            };
            if x > 0 {
                visit(pixel - 1);
            }
            if x + 1 < width {
                visit(pixel + 1);
            }
            if y > 0 {
                visit(pixel - width);
            }
            if y + 1 < height {
                visit(pixel + width);
            }
        }
        regions.push(region);
    }
    (regions, label)
}

pub fn as_naive(region: &Region) -> NaiveRegion {
    NaiveRegion {
        color: region.color,
        x1: region.x1,
        y1: region.y1,
        x2: region.x2,
        y2: region.y2,
        area: region.area,
        sum_x: region.sum_x,
        sum_y: region.sum_y,
    }
}

/// The regions of `color`, as the pipeline lists them: largest first, ties in raster order of their
/// first pixel; each with its flood-fill id.
#[allow(dead_code)]
pub fn largest_first(naive: &[NaiveRegion], color: u8) -> Vec<(usize, NaiveRegion)> {
    let mut regions: Vec<(usize, NaiveRegion)> =
        naive.iter().cloned().enumerate().filter(|(_, region)| region.color == color).collect();
    regions.sort_by(|a, b| b.1.area.cmp(&a.1.area).then(a.0.cmp(&b.0)));
    regions
}
