//! The low-level vision of the CMPack'02 report (section 1.1), CMVision style: a threshold table
//! maps each pixel's YUV value to a colour class; the colour map is run-length encoded; runs are
//! joined into 4-connected regions by union-find; regions are listed per colour, largest first,
//! and merged by density. Plain functions over flat arrays, no allocation per frame once the
//! buffers of a [`Segmentation`] have grown to the frame.

mod classify;
mod classify_gather;
mod classify_loads;
mod color_classes;
mod color_lists;
mod connect;
mod file_error;
mod flat_marks;
mod image_file;
mod learning;
mod lookup_choice;
mod merge;
mod merge_reach;
pub mod objects;
mod plane;
mod region;
mod region_sums;
mod row_masks;
mod runs;
mod segment_start;
mod segment_vectors;
mod segmenter;
pub mod sonar;
mod sort_network;
#[cfg(test)]
mod test_bytes;
mod threshold_table;
mod yuv_image;

pub use classify::classify;
pub use color_classes::{ColorClass, ColorClasses};
pub use color_lists::{RegionId, separate_by_color, sort_largest_first};
pub use connect::{RowRunMaps, encode_and_connect};
pub use file_error::FileError;
pub use image_file::{
    InputFormat, PNG_CHANNELS_KEYWORD, PNG_CHANNELS_RGB, PNG_CHANNELS_YUV, decode_yuv_image, read_yuv_image,
};
pub use learning::{
    DEFAULT_CONFIDENCE, DEFAULT_FALLOFF, LearningError, MAX_LEARNING_BITS, ThresholdLearner, spread_exponentially,
};
pub use merge::{MergeScratch, merge_regions, passes_density_test};
pub use region::{MinAreas, Region, RegionScratch, extract_regions, extract_regions_of_least_area, join_run_chains};
pub use runs::{NO_RUN, Run};
pub use segmenter::{ColorSegmenter, Segmentation, SegmenterOptions, Stage};
pub use threshold_table::{TableBits, ThresholdTable, TmCellOrder, UvOrder};
pub use yuv_image::{MAX_IMAGE_SIDE, YuvImage, rgb_to_yuv, yuv_to_rgb};
