//! The field file shipped in `config/field/` describes exactly the built-in default field.

use std::path::Path;

use cmpack_field::Field;

#[test]
fn the_shipped_default_field_file_equals_the_built_in_field() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/field/default.toml");
    let field = Field::from_toml_file(&path).unwrap();
    assert_eq!(field, Field::default());
}
