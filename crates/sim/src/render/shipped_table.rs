//! The threshold table and colour classes shipped for rendered frames (`config/vision/rendered.tm`
//! and `.col`, learned from rendered views), built into the library: the table everything that
//! looks at rendered frames uses unless told otherwise.

use std::path::Path;

use cmpack_vision::{ColorClasses, ColorSegmenter, FileError, SegmenterOptions, ThresholdTable};

/// The shipped table's bytes.
const RENDERED_TABLE: &[u8] = include_bytes!("../../../../config/vision/rendered.tm");
/// The shipped colour classes.
const RENDERED_CLASSES: &str = include_str!("../../../../config/vision/rendered.col");

/// A segmenter with the shipped table for rendered frames.
pub fn shipped_segmenter(options: SegmenterOptions) -> Result<ColorSegmenter, FileError> {
    let table = ThresholdTable::parse_tm(RENDERED_TABLE, Path::new("config/vision/rendered.tm"))?;
    Ok(ColorSegmenter::new(table, shipped_color_classes()?, options))
}

/// The shipped colour classes alone (their names and display colours), without the table.
pub fn shipped_color_classes() -> Result<ColorClasses, FileError> {
    ColorClasses::parse_col(RENDERED_CLASSES, Path::new("config/vision/rendered.col"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_built_in_table_parses_and_names_the_field_classes() {
        let segmenter = shipped_segmenter(SegmenterOptions::default()).unwrap();
        assert_eq!(segmenter.classes().index_of("orange"), Some(1));
        assert!(segmenter.table().cells().iter().any(|&class| class != 0));
    }
}
