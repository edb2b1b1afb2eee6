//! Per-colour region lists: regions under their colour's minimum area dropped, the rest largest first.

use crate::low_level::color_classes::ColorClasses;
use crate::low_level::instruction_set::Kernels;
use crate::low_level::region::Region;
#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::sort_network;

/// Index of a region in a [`Segmentation`](crate::Segmentation).
pub type RegionId = u32;

/// Fills `lists[c]` with the ids of colour `c`'s regions of at least its class's `min_area` pixels,
/// sorted by decreasing area (ties by id). `lists` gets one list per class; inner buffers are reused.
/// `keys` is scratch space.
pub fn separate_by_color(
    regions: &[Region],
    classes: &ColorClasses,
    lists: &mut Vec<Vec<RegionId>>,
    keys: &mut Vec<u64>,
) {
    separate_by_color_with(Kernels::process_default(), regions, classes, lists, keys);
}

/// As [`separate_by_color`], with `kernels`.
pub(crate) fn separate_by_color_with(
    kernels: Kernels,
    regions: &[Region],
    classes: &ColorClasses,
    lists: &mut Vec<Vec<RegionId>>,
    keys: &mut Vec<u64>,
) {
    lists.resize_with(classes.len(), Vec::new);
    for list in lists.iter_mut() {
        list.clear();
    }
    for (id, region) in regions.iter().enumerate() {
        let Some(class) = classes.get(region.color) else { continue };
        if region.area >= class.min_area {
            lists[region.color as usize].push(id as RegionId);
        }
    }
    for list in lists.iter_mut() {
        sort_largest_first_with(kernels, list, regions, keys);
    }
}

/// Sorts region ids by decreasing area, ties by increasing id. `keys` is scratch space: each id is
/// sorted as one integer that holds its area's complement above the id, which is much quicker than
/// comparing through the regions. Lists of 8 to 68 regions are sorted by a sorting network (of up
/// to 64, the rest inserted) at the AVX-512 level.
pub fn sort_largest_first(list: &mut [RegionId], regions: &[Region], keys: &mut Vec<u64>) {
    sort_largest_first_with(Kernels::process_default(), list, regions, keys);
}

/// As [`sort_largest_first`], with `kernels`.
pub(crate) fn sort_largest_first_with(
    kernels: Kernels,
    list: &mut [RegionId],
    regions: &[Region],
    keys: &mut Vec<u64>,
) {
    keys.clear();
    keys.extend(list.iter().map(|&id| (u64::from(!regions[id as usize].area) << 32) | u64::from(id)));
    let sorted = match kernels {
        #[cfg(target_arch = "x86_64")]
        Kernels::Avx512(token) => sort_network::sort_with_network(token, keys),
        _ => false,
    };
    if !sorted {
        keys.sort_unstable();
    }
    for (id, &key) in list.iter_mut().zip(keys.iter()) {
        *id = key as u32;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::low_level::color_classes::ColorClassSpec;
    use crate::low_level::runs::{NO_RUN, Run};

    #[test]
    fn small_regions_go_and_the_rest_come_largest_first() {
        let class = |min_area| ColorClassSpec { name: "c".into(), display_rgb: [0; 3], min_area, merge_density: 0.5 };
        let classes = ColorClasses::new(vec![class(1), class(3)]);
        let region = |width| Region::from_run(&Run { x: 0, y: 0, width, color: 1, parent: 0, next: NO_RUN }, 0);
        let regions = [region(3), region(2), region(9), region(3)];
        let mut lists = Vec::new();
        separate_by_color(&regions, &classes, &mut lists, &mut Vec::new());
        assert_eq!(lists, [vec![], vec![2, 0, 3]]);
    }
}
