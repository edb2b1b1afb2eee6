//! The declarations of `c/cmvision_like.h`, field for field.

use std::marker::{PhantomData, PhantomPinned};

/// Cells of the C table (4, 6 and 6 bits of Y, U and V).
pub const CMV_TABLE_CELLS: usize = 65536;
/// The most colour classes the C takes.
pub const CMV_MAX_COLORS: usize = 256;
/// Ends a chain of runs or a list of regions.
pub const CMV_NONE: i32 = -1;
/// `cmv_segment` succeeded.
pub const CMV_OK: i32 = 0;
/// `cmv_segment` ran out of memory.
pub const CMV_ERROR_NO_MEMORY: i32 = -1;

/// A run as the C stores it (`cmv_run`): after segmenting, `parent` is the region's root run and
/// `next` the next run of the region's chain ([`CMV_NONE`] at its end).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CmvRun {
    /// First column.
    pub x: u16,
    /// Row.
    pub y: u16,
    /// Number of pixels.
    pub width: u16,
    /// Colour-class index (0 = background).
    pub color: u8,
    /// Index of the region's root run.
    pub parent: i32,
    /// Index of the next run of the region's chain, or [`CMV_NONE`].
    pub next: i32,
}

/// A region as the C stores it (`cmv_region`): inclusive box, area, pixel index sums, its chain
/// of runs and the next region of its colour's list.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CmvRegion {
    /// Sum of the column indices of its pixels.
    pub sum_x: u64,
    /// Sum of the row indices of its pixels.
    pub sum_y: u64,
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
    /// Colour-class index.
    pub color: u8,
    /// First run of its chain (its root).
    pub run_start: i32,
    /// Last run of its chain.
    pub run_end: i32,
    /// Next region of its colour's list, or [`CMV_NONE`].
    pub next: i32,
}

/// The C context, only ever behind a pointer.
#[repr(C)]
pub struct CmvContext {
    _private: [u8; 0],
    _not_send_sync_or_unpin: PhantomData<(*mut u8, PhantomPinned)>,
}

unsafe extern "C" {
    /// See `cmv_create` in the header.
    pub fn cmv_create(
        table: *const u8,
        class_count: i32,
        min_area: *const u32,
        merge_density: *const f64,
    ) -> *mut CmvContext;
    /// See `cmv_destroy` in the header.
    pub fn cmv_destroy(ctx: *mut CmvContext);
    /// See `cmv_segment` in the header.
    pub fn cmv_segment(
        ctx: *mut CmvContext,
        y: *const u8,
        u: *const u8,
        v: *const u8,
        width: i32,
        height: i32,
        merge: i32,
    ) -> i32;
    /// See `cmv_color_map` in the header.
    pub fn cmv_color_map(ctx: *const CmvContext) -> *const u8;
    /// See `cmv_runs` in the header.
    pub fn cmv_runs(ctx: *const CmvContext) -> *const CmvRun;
    /// See `cmv_run_count` in the header.
    pub fn cmv_run_count(ctx: *const CmvContext) -> i32;
    /// See `cmv_regions` in the header.
    pub fn cmv_regions(ctx: *const CmvContext) -> *const CmvRegion;
    /// See `cmv_region_count` in the header.
    pub fn cmv_region_count(ctx: *const CmvContext) -> i32;
    /// See `cmv_color_list` in the header.
    pub fn cmv_color_list(ctx: *const CmvContext, color: i32) -> i32;
    /// See `cmv_color_count` in the header.
    pub fn cmv_color_count(ctx: *const CmvContext, color: i32) -> i32;
    /// `sizeof(cmv_run)`.
    #[cfg(test)]
    pub fn cmv_run_size() -> i32;
    /// `sizeof(cmv_region)`.
    #[cfg(test)]
    pub fn cmv_region_size() -> i32;
}
