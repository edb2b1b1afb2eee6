//! The low-level vision of the CMPack'02 report (section 1.1), CMVision style: a threshold table
//! maps each pixel's YUV value to a colour class; the colour map is run-length encoded; runs are
//! joined into 4-connected regions by union-find; regions are listed per colour, largest first,
//! and merged by density. Plain functions over flat arrays, no allocation per frame once the
//! buffers of a [`Segmentation`] have grown to the frame. The pipeline is [`low_level`]'s, one file
//! a stage; the objects and the visual sonar are built on its regions.

mod file_error;
mod image_file;
mod learning;
pub mod low_level;
pub mod objects;
mod plane;
pub mod sonar;
mod yuv_image;

pub use file_error::FileError;
pub use image_file::{
    InputFormat, PNG_CHANNELS_KEYWORD, PNG_CHANNELS_RGB, PNG_CHANNELS_YUV, decode_yuv_image, read_yuv_image,
};
pub use learning::{
    DEFAULT_CONFIDENCE, DEFAULT_FALLOFF, LearningError, MAX_LEARNING_BITS, ThresholdLearner, spread_exponentially,
};
pub use low_level::classify::classify;
pub use low_level::color_classes::{ColorClassSpec, ColorClasses};
pub use low_level::encode_and_connect::{RowRunMaps, encode_and_connect};
pub use low_level::extract_regions::{RegionScratch, extract_regions, extract_regions_of_least_area};
pub use low_level::instruction_set::{INSTRUCTION_SET_VARIABLE, InstructionSet, InstructionSetError};
pub use low_level::merge::{MergeScratch, merge_regions, passes_density_test};
pub use low_level::region::{MinAreas, Region, join_run_chains};
pub use low_level::runs::{NO_RUN, Run};
pub use low_level::segmenter::{ColorSegmenter, Segmentation, SegmenterOptions, Stage};
pub use low_level::sort::{RegionId, separate_by_color, sort_largest_first};
pub use low_level::threshold_table::{TableBits, ThresholdTable, TmCellOrder, UvOrder};
pub use yuv_image::{MAX_IMAGE_SIDE, YuvImage, rgb_to_yuv, yuv_to_rgb};
