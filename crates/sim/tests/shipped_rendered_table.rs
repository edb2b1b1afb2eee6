//! The threshold table and colour classes shipped for rendered frames (`config/vision/rendered.tm`
//! and `rendered.col`) are exactly what the renderer's default palette and camera effects give.
//! To make them again after changing those defaults: `CMPACK_WRITE_RENDERED_TABLE=1 cargo test -p
//! cmpack-sim --test shipped_rendered_table`.

use std::path::PathBuf;

use cmpack_sim::render::{
    CameraEffects, Palette, colour_class_file_text, rendered_colour_classes, rendered_threshold_table,
};

fn shipped(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../config/vision").join(name)
}

#[test]
fn the_shipped_table_and_classes_are_what_the_palette_gives() {
    let table = rendered_threshold_table(&Palette::default(), &CameraEffects::default()).to_tm_bytes();
    let classes = colour_class_file_text(&rendered_colour_classes(&Palette::default()));
    if std::env::var_os("CMPACK_WRITE_RENDERED_TABLE").is_some() {
        std::fs::write(shipped("rendered.tm"), &table).unwrap();
        std::fs::write(shipped("rendered.col"), &classes).unwrap();
    }
    assert!(std::fs::read(shipped("rendered.tm")).unwrap() == table, "rendered.tm differs from the palette's table");
    assert_eq!(std::fs::read_to_string(shipped("rendered.col")).unwrap(), classes);
}
