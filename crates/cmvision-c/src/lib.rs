//! A plain-C build of the classic CMVision low-level pipeline (threshold table, runs, union-find
//! over the runs, regions, per-colour lists by area, density merging), written as CMVision writes
//! it: scalar C99 at `-O2`, no processor-specific flags. It is not part of the robot's pipeline;
//! it serves as a baseline for the speed of `cmpack-vision` (measured side by side in this crate's
//! benchmark) and as a second, independent implementation to check `cmpack-vision`'s output
//! against, region for region.

mod ffi;

use std::ptr::NonNull;

use cmpack_vision::{ColorSegmenter, Region, SegmenterOptions, TableBits, YuvImage};

pub use ffi::{CMV_NONE, CmvRegion, CmvRun};

/// Why the C baseline cannot take a segmenter or a frame.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CmvisionError {
    /// The C takes CMVision's 4/6/6-bit tables only.
    #[error("the C baseline takes tables of 4, 6 and 6 bits, this one has {0:?}")]
    UnsupportedTableBits(TableBits),
    /// The C takes 1 to 256 colour classes.
    #[error("the C baseline takes 1 to 256 colour classes, found {0}")]
    ClassCount(usize),
    /// The C could not allocate its buffers.
    #[error("the C baseline ran out of memory")]
    OutOfMemory,
    /// The frame has more pixels than 31-bit run indices can count.
    #[error("a {width}x{height} frame is too large for the C baseline")]
    FrameTooLarge {
        /// Frame width in pixels.
        width: usize,
        /// Frame height in pixels.
        height: usize,
    },
}

/// The statistics both implementations give a region, for comparing them field by field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RegionStats {
    /// Number of pixels.
    pub area: u32,
    /// Leftmost column.
    pub x1: u16,
    /// Top row.
    pub y1: u16,
    /// Rightmost column.
    pub x2: u16,
    /// Bottom row.
    pub y2: u16,
    /// Sum of the column indices of its pixels.
    pub sum_x: u64,
    /// Sum of the row indices of its pixels.
    pub sum_y: u64,
}

impl From<&Region> for RegionStats {
    fn from(region: &Region) -> Self {
        let Region { area, x1, y1, x2, y2, sum_x, sum_y, .. } = *region;
        Self { area, x1, y1, x2, y2, sum_x, sum_y }
    }
}

impl From<&CmvRegion> for RegionStats {
    fn from(region: &CmvRegion) -> Self {
        let CmvRegion { area, x1, y1, x2, y2, sum_x, sum_y, .. } = *region;
        Self { area, x1, y1, x2, y2, sum_x, sum_y }
    }
}

/// The C pipeline with a segmenter's table and classes; owns the C context and its buffers,
/// which grow to the largest frame and are reused.
#[derive(Debug)]
pub struct CmvisionC {
    context: NonNull<ffi::CmvContext>,
    options: SegmenterOptions,
    /// Pixels of the last frame segmented (0 after a failure).
    pixels: usize,
}

impl CmvisionC {
    /// The C pipeline with `segmenter`'s table (classes it lacks already background), each
    /// class's minimum area and merge density, and its options (the chroma order and whether to
    /// merge).
    pub fn new(segmenter: &ColorSegmenter) -> Result<Self, CmvisionError> {
        let bits = segmenter.table().bits();
        if bits != TableBits::default() {
            return Err(CmvisionError::UnsupportedTableBits(bits));
        }
        let classes = segmenter.classes();
        if classes.is_empty() || classes.len() > ffi::CMV_MAX_COLORS {
            return Err(CmvisionError::ClassCount(classes.len()));
        }
        let min_areas: Vec<u32> = classes.iter().map(|class| class.min_area).collect();
        let densities: Vec<f64> = classes.iter().map(|class| class.merge_density).collect();
        let cells = segmenter.table().cells();
        assert_eq!(cells.len(), ffi::CMV_TABLE_CELLS, "a 4/6/6-bit table has 65536 cells");
        // SAFETY: the table has CMV_TABLE_CELLS cells and both lists one entry per class; the C
        // copies them all.
        let context =
            unsafe { ffi::cmv_create(cells.as_ptr(), classes.len() as i32, min_areas.as_ptr(), densities.as_ptr()) };
        let context = NonNull::new(context).ok_or(CmvisionError::OutOfMemory)?;
        Ok(Self { context, options: segmenter.options(), pixels: 0 })
    }

    /// Segments `image`: classes, runs, regions, lists and (if the options say so) merging.
    pub fn segment(&mut self, image: &YuvImage) -> Result<(), CmvisionError> {
        let (width, height) = (image.width(), image.height());
        self.pixels = 0;
        let too_large = CmvisionError::FrameTooLarge { width, height };
        let (width_c, height_c) = (i32::try_from(width), i32::try_from(height));
        let (Ok(width_c), Ok(height_c)) = (width_c, height_c) else { return Err(too_large) };
        let (y, u, v) = image.planes_for(self.options.uv_order);
        let merge = i32::from(self.options.merge_regions);
        // SAFETY: each plane holds width * height bytes; the context is live and ours.
        let status = unsafe {
            ffi::cmv_segment(self.context.as_ptr(), y.as_ptr(), u.as_ptr(), v.as_ptr(), width_c, height_c, merge)
        };
        match status {
            ffi::CMV_OK => {
                self.pixels = width * height;
                Ok(())
            }
            ffi::CMV_ERROR_NO_MEMORY => Err(CmvisionError::OutOfMemory),
            _ => Err(too_large),
        }
    }

    /// The class of every pixel of the last frame, row-major.
    pub fn color_map(&self) -> &[u8] {
        // SAFETY: the context is live; after a successful frame the map holds its pixels.
        unsafe { slice_or_empty(ffi::cmv_color_map(self.context.as_ptr()), self.pixels) }
    }

    /// The runs of the last frame, row by row.
    pub fn runs(&self) -> &[CmvRun] {
        // SAFETY: the context is live and holds this many runs.
        unsafe { slice_or_empty(ffi::cmv_runs(self.context.as_ptr()), self.run_count()) }
    }

    /// How many runs the last frame has.
    pub fn run_count(&self) -> usize {
        // SAFETY: the context is live.
        unsafe { ffi::cmv_run_count(self.context.as_ptr()) as usize }
    }

    /// Every region of the last frame by index, including those too small to be listed and
    /// those absorbed by merging; [`regions_of`](Self::regions_of) gives the kept ones.
    pub fn all_regions(&self) -> &[CmvRegion] {
        // SAFETY: the context is live and holds this many regions.
        unsafe {
            let count = ffi::cmv_region_count(self.context.as_ptr()) as usize;
            slice_or_empty(ffi::cmv_regions(self.context.as_ptr()), count)
        }
    }

    /// How many regions colour `color` has.
    pub fn region_count_of(&self, color: u8) -> usize {
        // SAFETY: the context is live.
        unsafe { ffi::cmv_color_count(self.context.as_ptr(), color.into()) as usize }
    }

    /// The regions of colour `color`, largest first.
    pub fn regions_of(&self, color: u8) -> impl Iterator<Item = &CmvRegion> + '_ {
        let regions = self.all_regions();
        // SAFETY: the context is live.
        let mut next = unsafe { ffi::cmv_color_list(self.context.as_ptr(), color.into()) };
        std::iter::from_fn(move || {
            let region = regions.get(usize::try_from(next).ok()?)?;
            next = region.next;
            Some(region)
        })
    }

    /// The runs of a region of the last frame, along its chain from its root.
    pub fn runs_of<'a>(&'a self, region: &CmvRegion) -> impl Iterator<Item = &'a CmvRun> + 'a {
        let runs = self.runs();
        let mut next = region.run_start;
        std::iter::from_fn(move || {
            let run = runs.get(usize::try_from(next).ok()?)?;
            next = run.next;
            Some(run)
        })
    }
}

impl Drop for CmvisionC {
    fn drop(&mut self) {
        // SAFETY: the context came from `cmv_create` and is freed once, here.
        unsafe { ffi::cmv_destroy(self.context.as_ptr()) }
    }
}

/// `count` elements from `pointer`, or none when there are none (the C may have no buffer yet).
///
/// # Safety
/// When `count` is non-zero, `pointer` must point to `count` initialised elements that live as
/// long as the returned slice.
unsafe fn slice_or_empty<'a, T>(pointer: *const T, count: usize) -> &'a [T] {
    if count == 0 || pointer.is_null() {
        return &[];
    }
    // SAFETY: as the caller promises.
    unsafe { std::slice::from_raw_parts(pointer, count) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_vision::{ColorClassSpec, ColorClasses, ThresholdTable};

    #[test]
    fn the_rust_declarations_have_the_c_layouts() {
        // SAFETY: the functions only return sizes.
        let (run_size, region_size) = unsafe { (ffi::cmv_run_size(), ffi::cmv_region_size()) };
        assert_eq!(run_size as usize, size_of::<CmvRun>());
        assert_eq!(region_size as usize, size_of::<CmvRegion>());
    }

    fn class(index: usize) -> ColorClassSpec {
        ColorClassSpec { name: format!("c{index}"), display_rgb: [0; 3], min_area: 1, merge_density: 0.5 }
    }

    #[test]
    fn only_4_6_6_bit_tables_and_1_to_256_classes_are_taken() {
        let options = SegmenterOptions::default();
        let bits = TableBits::new(3, 3, 3).unwrap();
        let classes = ColorClasses::new((0..3).map(class).collect());
        let segmenter = ColorSegmenter::new(ThresholdTable::new(bits), classes.clone(), options);
        assert_eq!(CmvisionC::new(&segmenter).unwrap_err(), CmvisionError::UnsupportedTableBits(bits));
        let table = ThresholdTable::new(TableBits::default());
        let segmenter = ColorSegmenter::new(table.clone(), ColorClasses::new(Vec::new()), options);
        assert_eq!(CmvisionC::new(&segmenter).unwrap_err(), CmvisionError::ClassCount(0));
        let segmenter = ColorSegmenter::new(table, classes, options);
        assert!(CmvisionC::new(&segmenter).is_ok());
    }

    #[test]
    fn a_fresh_baseline_has_no_results_and_a_frame_fills_them() {
        let mut table = ThresholdTable::new(TableBits::default());
        let orange = table.cell_index(200, 100, 220);
        table.cells_mut()[orange] = 2;
        let options = SegmenterOptions::default();
        let segmenter = ColorSegmenter::new(table, ColorClasses::new((0..3).map(class).collect()), options);
        let mut baseline = CmvisionC::new(&segmenter).unwrap();
        assert!(baseline.color_map().is_empty() && baseline.runs().is_empty());
        assert_eq!(baseline.regions_of(2).count(), 0);
        // A 2 x 2 orange block in the top-left corner of a 3 x 3 frame of black.
        let plane = |value: u8| (0..9).map(|i| if i % 3 < 2 && i < 6 { value } else { 0 }).collect::<Vec<u8>>();
        let image = YuvImage::from_planes(3, 3, &plane(200), &plane(100), &plane(220)).unwrap();
        baseline.segment(&image).unwrap();
        assert_eq!(baseline.color_map(), [2, 2, 0, 2, 2, 0, 0, 0, 0]);
        // Two orange runs, each followed by its row's background, and the last row's background.
        assert_eq!(baseline.run_count(), 5);
        let regions: Vec<RegionStats> = baseline.regions_of(2).map(RegionStats::from).collect();
        assert_eq!(regions, [RegionStats { area: 4, x1: 0, y1: 0, x2: 1, y2: 1, sum_x: 2, sum_y: 2 }]);
        let region = baseline.regions_of(2).next().unwrap();
        let chain: Vec<(u16, u16)> = baseline.runs_of(region).map(|run| (run.x, run.y)).collect();
        assert_eq!(chain, [(0, 0), (0, 1)]);
    }
}
