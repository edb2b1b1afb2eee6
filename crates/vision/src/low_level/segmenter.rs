//! The whole low-level pipeline: threshold table lookup, runs, connected components, regions,
//! per-colour sorted lists and merging, into buffers that are reused from frame to frame.

use crate::low_level::classify::classify_and_mark;
use crate::low_level::color_classes::ColorClasses;
use crate::low_level::encode_and_connect::{MaskSource, RowRunMaps, encode_and_join_with};
use crate::low_level::extract_regions::{RegionScratch, extract_encoded_regions};
use crate::low_level::instruction_set::{InstructionSet, InstructionSetError, Kernels};
use crate::low_level::merge::{MergeScratch, merge_regions_with};
use crate::low_level::region::{MinAreas, Region};
use crate::low_level::runs::Run;
use crate::low_level::sort::{RegionId, separate_by_color_with};
use crate::low_level::threshold_table::{ThresholdTable, UvOrder};
use crate::yuv_image::YuvImage;

/// The stages of the pipeline, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Stage {
    /// Threshold table lookup into the colour map (with AVX-512 VBMI, also marking where segments
    /// start and which pixels match the pixel above, for the next stage).
    Classify,
    /// Run-length encoding with union-find over the runs.
    EncodeAndConnect,
    /// Region statistics and run chains; regions under their colour's minimum area dropped.
    ExtractRegions,
    /// Per-colour lists, largest first.
    SortRegions,
    /// Density-based merging.
    MergeRegions,
}

impl Stage {
    /// All stages in pipeline order.
    pub const ALL: [Stage; 5] =
        [Stage::Classify, Stage::EncodeAndConnect, Stage::ExtractRegions, Stage::SortRegions, Stage::MergeRegions];

    /// A short name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Classify => "classify",
            Stage::EncodeAndConnect => "encode_and_connect",
            Stage::ExtractRegions => "extract_regions",
            Stage::SortRegions => "sort_regions",
            Stage::MergeRegions => "merge_regions",
        }
    }
}

/// Options of the pipeline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmenterOptions {
    /// Which image chroma plane indexes the table's U axis.
    pub uv_order: UvOrder,
    /// Whether to merge regions by density.
    pub merge_regions: bool,
}

impl Default for SegmenterOptions {
    fn default() -> Self {
        Self { uv_order: UvOrder::Uv, merge_regions: true }
    }
}

/// A threshold table with its colour classes, ready to segment frames.
#[derive(Debug, Clone)]
pub struct ColorSegmenter {
    table: ThresholdTable,
    classes: ColorClasses,
    options: SegmenterOptions,
    /// Each class's minimum region area (no region of a colour without a class is kept).
    min_areas: Box<MinAreas>,
    /// The kernels every stage runs.
    kernels: Kernels,
}

impl ColorSegmenter {
    /// Cells of `table` naming a class that `classes` lacks become background. The segmenter runs
    /// the kernels of [`InstructionSet::process_default`] (see
    /// [`with_instruction_set`](Self::with_instruction_set)).
    pub fn new(mut table: ThresholdTable, classes: ColorClasses, options: SegmenterOptions) -> Self {
        table.clear_classes_from(classes.len());
        let min_areas =
            Box::new(std::array::from_fn(|color| classes.get(color as u8).map_or(u32::MAX, |class| class.min_area)));
        Self { table, classes, options, min_areas, kernels: Kernels::process_default() }
    }

    /// The same segmenter running the kernels of `instruction_set`; an error, and no segmenter,
    /// where this processor lacks it. Every instruction set gives the same segmentation.
    pub fn with_instruction_set(mut self, instruction_set: InstructionSet) -> Result<Self, InstructionSetError> {
        self.kernels = instruction_set.kernels()?;
        Ok(self)
    }

    /// The instruction set the segmenter runs.
    pub fn instruction_set(&self) -> InstructionSet {
        self.kernels.instruction_set()
    }

    /// The table in use.
    pub fn table(&self) -> &ThresholdTable {
        &self.table
    }

    /// The colour classes.
    pub fn classes(&self) -> &ColorClasses {
        &self.classes
    }

    /// The options it was made with.
    pub fn options(&self) -> SegmenterOptions {
        self.options
    }

    /// Segments `image` into `segmentation`, reusing its buffers.
    pub fn segment(&self, image: &YuvImage, segmentation: &mut Segmentation) {
        self.segment_observed(image, segmentation, |_| {});
    }

    /// As [`segment`](Self::segment), calling `after_stage` as each stage finishes (for timing).
    pub fn segment_observed(&self, image: &YuvImage, out: &mut Segmentation, mut after_stage: impl FnMut(Stage)) {
        let (width, height) = (image.width(), image.height());
        out.width = width;
        out.height = height;
        out.color_map.resize(width * height, 0);
        let flat_marks = out.row_maps.flat_marks_mut();
        let (table, uv_order) = (&self.table, self.options.uv_order);
        let marked = classify_and_mark(self.kernels, image, table, uv_order, &mut out.color_map, flat_marks);
        after_stage(Stage::Classify);
        self.segment_classified(out, marked, after_stage);
    }

    /// Segments an already classified colour map of `width` x `height` class indices (row by row),
    /// as [`ColorSegmenter::segment`] does after its classify stage. Indices past the colour classes
    /// count as background.
    pub fn segment_color_map(&self, color_map: &[u8], width: usize, height: usize, out: &mut Segmentation) {
        let pixels = (width * height).min(color_map.len());
        out.width = width;
        out.height = pixels.checked_div(width).unwrap_or(0);
        out.color_map.clear();
        let class_count = self.classes.len();
        out.color_map.extend(
            color_map[..out.width * out.height]
                .iter()
                .map(|&class| if usize::from(class) < class_count { class } else { 0 }),
        );
        self.segment_classified(out, false, |_| {});
    }

    /// The stages after classification; `flat_marked` says whether the classification left its
    /// flat marks in the row maps.
    fn segment_classified(&self, out: &mut Segmentation, flat_marked: bool, mut after_stage: impl FnMut(Stage)) {
        let (width, height) = (out.width, out.height);
        let (color_map, runs, maps) = (&out.color_map, &mut out.runs, &mut out.row_maps);
        let masks = if flat_marked { MaskSource::FlatMarks } else { MaskSource::ColorMap };
        out.run_count = encode_and_join_with(self.kernels, color_map, width, height, runs, maps, masks);
        after_stage(Stage::EncodeAndConnect);
        // Regions under their colour's minimum area are dropped here, before they are listed.
        let runs = &mut out.runs[..out.run_count];
        extract_encoded_regions(self.kernels, runs, &mut out.region_scratch, &self.min_areas, &mut out.regions);
        after_stage(Stage::ExtractRegions);
        separate_by_color_with(self.kernels, &out.regions, &self.classes, &mut out.lists, &mut out.order_keys);
        after_stage(Stage::SortRegions);
        if self.options.merge_regions {
            for (color, list) in out.lists.iter_mut().enumerate().skip(1) {
                let density = self.classes.get(color as u8).map_or(1.0, |class| class.merge_density);
                let runs = &mut out.runs[..out.run_count];
                merge_regions_with(self.kernels, list, &mut out.regions, runs, density, &mut out.merge_scratch);
            }
        }
        after_stage(Stage::MergeRegions);
    }
}

/// One frame's low-level vision: the colour map, the runs and the regions of each colour,
/// largest first. Create once and pass to every [`ColorSegmenter::segment`] call.
#[derive(Debug, Clone, Default)]
pub struct Segmentation {
    width: usize,
    height: usize,
    color_map: Vec<u8>,
    /// Run buffer; the first `run_count` are this frame's.
    runs: Vec<Run>,
    run_count: usize,
    regions: Vec<Region>,
    row_maps: RowRunMaps,
    region_scratch: RegionScratch,
    lists: Vec<Vec<RegionId>>,
    /// Sort keys, scratch space of the sorting.
    order_keys: Vec<u64>,
    /// Scratch space of the merging.
    merge_scratch: MergeScratch,
}

impl Segmentation {
    /// Empty buffers; they grow to the first frame's needs and are reused after that.
    pub fn new() -> Self {
        Self::default()
    }

    /// Frame width in pixels.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Frame height in pixels.
    pub fn height(&self) -> usize {
        self.height
    }

    /// The class index of every pixel, row-major.
    pub fn color_map(&self) -> &[u8] {
        &self.color_map
    }

    /// The runs, row by row; each run's `parent` is its region's root run.
    pub fn runs(&self) -> &[Run] {
        &self.runs[..self.run_count]
    }

    /// A region by id (as listed by [`regions_of`](Self::regions_of)).
    pub fn region(&self, id: RegionId) -> &Region {
        &self.regions[id as usize]
    }

    /// The region ids of colour `color`, largest first (empty for unknown colours).
    pub fn region_ids_of(&self, color: u8) -> &[RegionId] {
        self.lists.get(color as usize).map_or(&[], Vec::as_slice)
    }

    /// The regions of colour `color`, largest first.
    pub fn regions_of(&self, color: u8) -> impl Iterator<Item = &Region> + '_ {
        self.region_ids_of(color).iter().map(|&id| self.region(id))
    }

    /// The runs that make up a region.
    pub fn runs_of<'a>(&'a self, region: &Region) -> impl Iterator<Item = &'a Run> + 'a {
        region.runs(self.runs())
    }
}
