//! The threshold table shipped for rendered frames (`config/vision/rendered.tm`) is the one learned
//! from the labels of the shipped number of random rendered views, and the colour classes
//! (`rendered.col`) are the renderer's palette classes. To make them again after changing the
//! renderer or the learning: `CMPACK_WRITE_RENDERED_TABLE=1 cargo test --release -p cmpack-sim --test
//! shipped_rendered_table`.

use std::path::PathBuf;

use cmpack_field::Field;
use cmpack_sim::render::{
    LEARNING_SEED, LEARNING_VIEWS, Palette, RenderParameters, colour_class_file_text, learned_threshold_table,
    rendered_colour_classes,
};

fn shipped(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../config/vision").join(name)
}

#[test]
fn the_shipped_table_is_learned_from_rendered_views_and_the_classes_are_the_palettes() {
    let parameters = RenderParameters::default();
    let table = learned_threshold_table(&Field::default(), &parameters, LEARNING_VIEWS, LEARNING_SEED).unwrap();
    let table = table.to_tm_bytes();
    let classes = colour_class_file_text(&rendered_colour_classes(&Palette::default()));
    if std::env::var_os("CMPACK_WRITE_RENDERED_TABLE").is_some() {
        std::fs::write(shipped("rendered.tm"), &table).unwrap();
        std::fs::write(shipped("rendered.col"), &classes).unwrap();
    }
    assert!(std::fs::read(shipped("rendered.tm")).unwrap() == table, "rendered.tm differs from the learned table");
    assert_eq!(std::fs::read_to_string(shipped("rendered.col")).unwrap(), classes);
}
