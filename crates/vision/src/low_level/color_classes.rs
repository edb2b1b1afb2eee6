//! Colour classes as CMVision's `.col` files describe them:
//! `index (r g b) "name" min_area merge_density`, one class per line, index 0 the background.

use std::path::{Path, PathBuf};

use crate::file_error::FileError;

/// One line of a `.col` file: a color class's name, how to show it, and how its regions are
/// filtered and merged (the class itself, as the field knows it, is `cmpack_field::FieldColor`).
#[derive(Debug, Clone, PartialEq)]
pub struct ColorClassSpec {
    /// The class name, e.g. `orange`.
    pub name: String,
    /// The colour used to draw this class, RGB.
    pub display_rgb: [u8; 3],
    /// Regions smaller than this many pixels are dropped.
    pub min_area: u32,
    /// Two regions merge when their combined area over the area of their combined box exceeds this.
    pub merge_density: f64,
}

/// The colour classes of a threshold table, indexed by class index (0 = background).
#[derive(Debug, Clone, PartialEq)]
pub struct ColorClasses {
    classes: Vec<ColorClassSpec>,
}

impl ColorClasses {
    /// Classes from a list whose position is the class index; the first is the background.
    pub fn new(classes: Vec<ColorClassSpec>) -> Self {
        Self { classes }
    }

    /// Reads a `.col` file.
    pub fn read_col(path: &Path) -> Result<Self, FileError> {
        let text = std::fs::read_to_string(path).map_err(|source| FileError::Read { path: path.to_owned(), source })?;
        Self::parse_col(&text, path)
    }

    /// Parses `.col` text; `path` names the source in errors. Blank lines and lines starting with `#`
    /// are skipped; the indices must run 0, 1, 2, ... in order.
    pub fn parse_col(text: &str, path: &Path) -> Result<Self, FileError> {
        let mut classes = Vec::new();
        for (line_index, line) in text.lines().enumerate() {
            let trimmed = line.trim();
            if trimmed.is_empty() || trimmed.starts_with('#') {
                continue;
            }
            let line_error = |message: String| FileError::Line { path: path.to_owned(), line: line_index + 1, message };
            let (index, class) = parse_class_line(trimmed).map_err(line_error)?;
            if index != classes.len() {
                return Err(line_error(format!("class index {index} out of order: expected {}", classes.len())));
            }
            if classes.len() == 256 {
                return Err(line_error("more than 256 classes: a threshold cell holds one byte".to_owned()));
            }
            classes.push(class);
        }
        if classes.is_empty() {
            return Err(FileError::Content { path: PathBuf::from(path), message: "no colour classes".to_owned() });
        }
        Ok(Self { classes })
    }

    /// Number of classes, background included.
    pub fn len(&self) -> usize {
        self.classes.len()
    }

    /// True when there are no classes (never for a parsed file).
    pub fn is_empty(&self) -> bool {
        self.classes.is_empty()
    }

    /// The class with this index.
    pub fn get(&self, index: u8) -> Option<&ColorClassSpec> {
        self.classes.get(index as usize)
    }

    /// All classes in index order.
    pub fn iter(&self) -> impl Iterator<Item = &ColorClassSpec> {
        self.classes.iter()
    }

    /// The index of the class called `name`.
    pub fn index_of(&self, name: &str) -> Option<u8> {
        self.classes.iter().position(|class| class.name == name).map(|index| index as u8)
    }

    /// Sets every class's minimum region area to `min_area`.
    pub fn set_min_area(&mut self, min_area: u32) {
        for class in &mut self.classes {
            class.min_area = min_area;
        }
    }
}

/// Parses `index (r g b) "name" min_area merge_density`.
fn parse_class_line(line: &str) -> Result<(usize, ColorClassSpec), String> {
    let expected = "expected `index (r g b) \"name\" min_area merge_density`";
    let (index_text, rest) = line.split_once('(').ok_or_else(|| format!("no `(` before the colour: {expected}"))?;
    let (rgb_text, rest) = rest.split_once(')').ok_or_else(|| format!("no `)` after the colour: {expected}"))?;
    let rest = rest.trim_start();
    let rest = rest.strip_prefix('"').ok_or_else(|| format!("no quoted name after the colour: {expected}"))?;
    let (name, numbers_text) = rest.split_once('"').ok_or_else(|| "the name's closing quote is missing".to_owned())?;

    let index = parse_number::<usize>(index_text.trim(), "class index")?;
    let rgb: Vec<&str> = rgb_text.split_whitespace().collect();
    let [r, g, b] = rgb[..] else {
        return Err(format!("display colour needs three numbers 0-255, found `({rgb_text})`"));
    };
    let display_rgb = [parse_number(r, "red")?, parse_number(g, "green")?, parse_number(b, "blue")?];
    let numbers: Vec<&str> = numbers_text.split_whitespace().collect();
    let [min_area_text, density_text] = numbers[..] else {
        return Err(format!("after the name, {expected}; found `{}`", numbers_text.trim()));
    };
    let min_area = parse_number(min_area_text, "min_area")?;
    let merge_density: f64 = parse_number(density_text, "merge_density")?;
    if !(0.0..=1.0).contains(&merge_density) {
        return Err(format!("merge_density {merge_density} is outside 0..1"));
    }
    Ok((index, ColorClassSpec { name: name.to_owned(), display_rgb, min_area, merge_density }))
}

fn parse_number<T: std::str::FromStr>(text: &str, field: &str) -> Result<T, String> {
    text.parse().map_err(|_| format!("{field}: `{text}` is not a valid {}", std::any::type_name::<T>()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<ColorClasses, FileError> {
        ColorClasses::parse_col(text, Path::new("test.col"))
    }

    #[test]
    fn reads_cmvision_lines() {
        let classes = parse("0 (128 128 128) \"unclassified\" 8 1.00\n4 (235 127 52) \"orange\" 8 0.75\n");
        let error = classes.unwrap_err().to_string();
        assert_eq!(error, "test.col: line 2: class index 4 out of order: expected 1");
        let classes =
            parse("0 (128 128 128) \"unclassified\" 8 1.00\n\n1 (235 127 52) \"orange ball\" 5 0.6\n").unwrap();
        assert_eq!(classes.len(), 2);
        let orange = classes.get(1).unwrap();
        assert_eq!(
            orange,
            &ColorClassSpec {
                name: "orange ball".into(),
                display_rgb: [235, 127, 52],
                min_area: 5,
                merge_density: 0.6
            }
        );
        assert_eq!(classes.index_of("orange ball"), Some(1));
    }

    #[test]
    fn malformed_lines_name_line_and_field() {
        let cases = [
            ("0 128 128 128 \"x\" 8 1", "line 1: no `(`"),
            ("0 (128 128) \"x\" 8 1", "three numbers"),
            ("0 (128 128 300) \"x\" 8 1", "blue: `300`"),
            ("0 (1 2 3) x 8 1", "no quoted name"),
            ("0 (1 2 3) \"x\" 8", "after the name"),
            ("0 (1 2 3) \"x\" -8 1", "min_area: `-8`"),
            ("0 (1 2 3) \"x\" 8 1.5", "outside 0..1"),
        ];
        for (text, expected) in cases {
            let error = parse(text).unwrap_err().to_string();
            assert!(error.contains(expected), "{text}: {error}");
        }
        assert!(parse("# only a comment\n").unwrap_err().to_string().contains("no colour classes"));
    }
}
