//! The threshold table and colour classes shipped for rendered frames (`config/vision/rendered.tm`
//! and `.col`, learned from rendered views), built into the binary: the default table of the
//! commands that look at rendered frames.

use std::path::Path;

use anyhow::{Context, Result};
use cmpack_vision::{ColorClasses, ColorSegmenter, SegmenterOptions, ThresholdTable};

/// The shipped table's bytes.
const RENDERED_TABLE: &[u8] = include_bytes!("../../../config/vision/rendered.tm");
/// The shipped colour classes.
const RENDERED_CLASSES: &str = include_str!("../../../config/vision/rendered.col");

/// A segmenter with the shipped table for rendered frames.
pub fn rendered_frame_segmenter(options: SegmenterOptions) -> Result<ColorSegmenter> {
    let table = ThresholdTable::parse_tm(RENDERED_TABLE, Path::new("config/vision/rendered.tm"))
        .context("the built-in table for rendered frames")?;
    let classes = ColorClasses::parse_col(RENDERED_CLASSES, Path::new("config/vision/rendered.col"))
        .context("the built-in colour classes for rendered frames")?;
    Ok(ColorSegmenter::new(table, classes, options))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_built_in_table_parses_and_names_the_field_classes() {
        let segmenter = rendered_frame_segmenter(SegmenterOptions::default()).unwrap();
        assert_eq!(segmenter.classes().index_of("orange"), Some(1));
        assert!(segmenter.table().cells().iter().any(|&class| class != 0));
    }
}
