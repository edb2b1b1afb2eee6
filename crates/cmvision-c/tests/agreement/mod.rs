//! Whether the C baseline and `cmpack-vision` segment a frame alike: the same colour map, the
//! same runs with the same roots, and for every colour the same regions in the same order, each
//! made of the same runs.

use cmpack_cmvision_c::{CmvisionC, RegionStats};
use cmpack_vision::{ColorSegmenter, Segmentation, YuvImage};

/// What a frame's segmentation came to, for the tests' own checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Outcome {
    /// Regions listed, over all colours.
    pub regions: usize,
    /// Regions found (before minimum areas and merging), over all colours.
    pub regions_found: usize,
}

/// Segments `image` with both and returns the first difference found, if any.
pub fn compare(
    segmenter: &ColorSegmenter,
    baseline: &mut CmvisionC,
    image: &YuvImage,
    segmentation: &mut Segmentation,
) -> Result<Outcome, String> {
    segmenter.segment(image, segmentation);
    baseline.segment(image).map_err(|error| error.to_string())?;
    if baseline.color_map() != segmentation.color_map() {
        return Err("colour maps differ".into());
    }
    if baseline.run_count() != segmentation.runs().len() {
        return Err(format!("{} runs in C, {} in cmpack", baseline.run_count(), segmentation.runs().len()));
    }
    for (index, (c, rust)) in baseline.runs().iter().zip(segmentation.runs()).enumerate() {
        let c_run = (c.x, c.y, c.width, c.color, c.parent as u32);
        let rust_run = (rust.x, rust.y, rust.width, rust.color, rust.parent);
        if c_run != rust_run {
            return Err(format!("run {index}: (x, y, width, colour, root) {c_run:?} in C, {rust_run:?} in cmpack"));
        }
    }
    let mut outcome = Outcome { regions_found: baseline.all_regions().len(), ..Outcome::default() };
    for color in 1..segmenter.classes().len() as u8 {
        let c_regions: Vec<RegionStats> = baseline.regions_of(color).map(RegionStats::from).collect();
        let rust_regions: Vec<RegionStats> = segmentation.regions_of(color).map(RegionStats::from).collect();
        if c_regions != rust_regions {
            return Err(format!("colour {color}: regions\n  C      {c_regions:?}\n  cmpack {rust_regions:?}"));
        }
        if baseline.region_count_of(color) != c_regions.len() {
            return Err(format!("colour {color}: the C counts {} regions", baseline.region_count_of(color)));
        }
        outcome.regions += c_regions.len();
        for (position, (c, rust)) in baseline.regions_of(color).zip(segmentation.regions_of(color)).enumerate() {
            let mut c_runs: Vec<(u16, u16, u16)> = baseline.runs_of(c).map(|run| (run.x, run.y, run.width)).collect();
            let mut rust_runs: Vec<(u16, u16, u16)> =
                segmentation.runs_of(rust).map(|run| (run.x, run.y, run.width)).collect();
            c_runs.sort_unstable();
            rust_runs.sort_unstable();
            let c_area: u32 = c_runs.iter().map(|run| u32::from(run.2)).sum();
            if c_runs != rust_runs || c_area != c.area {
                return Err(format!(
                    "colour {color}, region {position}: runs\n  C      {c_runs:?}\n  cmpack {rust_runs:?}"
                ));
            }
        }
    }
    Ok(outcome)
}
