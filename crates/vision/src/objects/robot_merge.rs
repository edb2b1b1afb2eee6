//! Merging a robot's uniform patches: two same-colour patches that share scanlines belong to one
//! robot if, over those scanlines, their average horizontal gap is small against the sum of the boxes' widths
//! and the median of each scanline's longest run of green between them is short (a few noise pixels
//! do not split a robot; a thin band of field between two robots does).

use cmpack_field::FieldColor;

use crate::low_level::region::Region;
use crate::low_level::segmenter::Segmentation;
use crate::low_level::sort::RegionId;
use crate::objects::RobotParameters;
use crate::objects::view_geometry::color_at;

/// A patch's leftmost and rightmost column on each of its rows.
#[derive(Debug, Clone, PartialEq)]
pub struct RowExtents {
    first_row: u16,
    columns: Vec<Option<(u16, u16)>>,
}

impl RowExtents {
    /// The extents of `region`'s runs.
    pub fn of_region(segmentation: &Segmentation, region: &Region) -> Self {
        let mut columns = vec![None; region.box_height() as usize];
        for run in segmentation.runs_of(region) {
            let slot: &mut Option<(u16, u16)> = &mut columns[usize::from(run.y - region.y1)];
            let (start, end) = (run.x, run.x + run.width - 1);
            *slot = Some(slot.map_or((start, end), |(low, high)| (low.min(start), high.max(end))));
        }
        Self { first_row: region.y1, columns }
    }

    /// The leftmost and rightmost column on row `y`, if the patch has pixels there.
    pub fn on_row(&self, y: u16) -> Option<(u16, u16)> {
        self.columns.get(usize::from(y.checked_sub(self.first_row)?)).copied().flatten()
    }
}

/// The longest run of green pixels in row `y` from column `start` to `end` (inclusive).
fn longest_green_run(segmentation: &Segmentation, y: u16, start: u16, end: u16) -> u32 {
    let (mut longest, mut current) = (0, 0);
    for x in start..=end {
        if color_at(segmentation, i64::from(x), i64::from(y)) == Some(FieldColor::Green.index()) {
            current += 1;
            longest = longest.max(current);
        } else {
            current = 0;
        }
    }
    longest
}

/// Whether two patches belong to one robot.
pub fn belong_together(
    segmentation: &Segmentation,
    (first, first_rows): (&Region, &RowExtents),
    (second, second_rows): (&Region, &RowExtents),
    parameters: &RobotParameters,
) -> bool {
    let (top, bottom) = (first.y1.max(second.y1), first.y2.min(second.y2));
    let mut gaps = 0u64;
    let mut green_runs = Vec::new();
    for y in top..=bottom {
        let (Some((a_low, a_high)), Some((b_low, b_high))) = (first_rows.on_row(y), second_rows.on_row(y)) else {
            continue;
        };
        let (left_end, right_start) = if a_high < b_low { (a_high, b_low) } else { (b_high, a_low) };
        if right_start > left_end + 1 {
            gaps += u64::from(right_start - left_end - 1);
            green_runs.push(longest_green_run(segmentation, y, left_end + 1, right_start - 1));
        } else {
            green_runs.push(0);
        }
    }
    if green_runs.is_empty() {
        return false;
    }
    let average_gap = gaps as f64 / green_runs.len() as f64;
    let widths = f64::from(first.box_width() + second.box_width());
    green_runs.sort_unstable();
    let median_green = green_runs[green_runs.len() / 2];
    average_gap <= parameters.max_gap_per_widths * widths && median_green < parameters.min_green_separation
}

/// Groups the patches `ids` into robots: each group's ids, by union of the pairs that belong together.
pub fn group_patches(
    segmentation: &Segmentation,
    ids: &[RegionId],
    parameters: &RobotParameters,
) -> Vec<Vec<RegionId>> {
    let extents: Vec<RowExtents> =
        ids.iter().map(|&id| RowExtents::of_region(segmentation, segmentation.region(id))).collect();
    let mut parent: Vec<usize> = (0..ids.len()).collect();
    fn root(parent: &mut [usize], mut index: usize) -> usize {
        while parent[index] != index {
            parent[index] = parent[parent[index]];
            index = parent[index];
        }
        index
    }
    for i in 0..ids.len() {
        for j in i + 1..ids.len() {
            let (first, second) = (segmentation.region(ids[i]), segmentation.region(ids[j]));
            if belong_together(segmentation, (first, &extents[i]), (second, &extents[j]), parameters) {
                let (a, b) = (root(&mut parent, i), root(&mut parent, j));
                parent[a.max(b)] = a.min(b);
            }
        }
    }
    let mut groups: Vec<Vec<RegionId>> = Vec::new();
    let mut group_of_root = vec![usize::MAX; ids.len()];
    for (index, &id) in ids.iter().enumerate() {
        let top = root(&mut parent, index);
        if group_of_root[top] == usize::MAX {
            group_of_root[top] = groups.len();
            groups.push(Vec::new());
        }
        groups[group_of_root[top]].push(id);
    }
    groups
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::segmentation_of;

    fn groups(rows: &[&str]) -> Vec<Vec<RegionId>> {
        let segmentation = segmentation_of(rows);
        group_patches(&segmentation, segmentation.region_ids_of(FieldColor::Red.index()), &RobotParameters::default())
    }

    #[test]
    fn patches_split_by_a_few_noise_pixels_are_one_robot() {
        let found = groups(&["rrr.rrr", "rrr..rr", "rrrg.rr", "rrr.rrr"]);
        assert_eq!(found.len(), 1);
        assert_eq!(found[0].len(), 2);
    }

    #[test]
    fn a_thin_band_of_field_between_patches_keeps_two_robots() {
        assert_eq!(groups(&["rrrggrrr", "rrrggrrr", "rrrggrrr", "rrrggrrr"]).len(), 2);
    }

    #[test]
    fn patches_far_apart_or_on_other_scanlines_are_separate() {
        assert_eq!(groups(&["rr..........rr", "rr..........rr"]).len(), 2, "gap of 10 against widths of 2 and 2");
        assert_eq!(groups(&["rrr...", "rrr...", "...rrr", "...rrr"]).len(), 2, "no shared scanline");
    }

    #[test]
    fn row_extents_cover_every_run_of_a_row() {
        let segmentation = segmentation_of(&["r.r", "rrr"]);
        let region = segmentation.regions_of(FieldColor::Red.index()).next().unwrap();
        let extents = RowExtents::of_region(&segmentation, region);
        assert_eq!((extents.on_row(0), extents.on_row(1), extents.on_row(2)), (Some((0, 2)), Some((0, 2)), None));
    }
}
