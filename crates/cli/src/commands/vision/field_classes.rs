//! The colour classes of a `.col` file found by name and put where the object detectors look for
//! them: the detectors read the field's class indices (orange 1, pink 2, ...), while real files
//! number their classes their own way (Tekkotsu's `default.col` has orange at 4). The threshold
//! table is renumbered to match, so that a file in any order, with extra classes or missing some,
//! is seen as it means.

use std::path::Path;

use anyhow::{Result, bail};
use cmpack_field::FieldColor;
use cmpack_vision::{ColorClassSpec, ColorClasses, ThresholdTable};

/// Other names the files use for a field class, lowercase.
fn other_names(class: FieldColor) -> &'static [&'static str] {
    match class {
        FieldColor::Orange => &["ball"],
        FieldColor::Cyan => &["skyblue", "sky-blue", "sky_blue", "sky blue"],
        _ => &[],
    }
}

/// The index in `classes` of the field's `class`, by its name or one of its other names (in any case).
fn index_by_name(classes: &ColorClasses, class: FieldColor) -> Option<u8> {
    let names = std::iter::once(class.name()).chain(other_names(class).iter().copied());
    let matches = |name: &str| names.clone().any(|wanted| name.trim().eq_ignore_ascii_case(wanted));
    classes.iter().position(|candidate| matches(&candidate.name)).and_then(|index| u8::try_from(index).ok())
}

/// Reads the threshold table `thresholds` and the colour classes `colors`, renumbered into the
/// field's class order by [`in_field_order`]; the field classes the file lacks are named on
/// standard error.
pub fn read_in_field_order(thresholds: &Path, colors: &Path) -> Result<(ThresholdTable, ColorClasses)> {
    let file_classes = ColorClasses::read_col(colors)?;
    check_ball_class(&file_classes, colors)?;
    let (table, classes, missing) = in_field_order(ThresholdTable::read_tm(thresholds)?, &file_classes);
    if !missing.is_empty() {
        eprintln!(
            "note: {} has no class named {}: what is made of those colours is not seen",
            colors.display(),
            missing.join(", ")
        );
    }
    Ok((table, classes))
}

/// Refuses colour classes (read from `path`) without the ball's orange, which the detectors need.
fn check_ball_class(classes: &ColorClasses, path: &Path) -> Result<()> {
    if index_by_name(classes, FieldColor::Orange).is_none() {
        bail!("{}: no class named \"orange\" (or \"ball\"): the detectors need the ball's colour", path.display());
    }
    Ok(())
}

/// `table` and `classes` renumbered into the field's class order; classes the field does not know
/// become background. The field classes the file lacks are returned, by name, so that the caller
/// can say what cannot be seen.
fn in_field_order(table: ThresholdTable, classes: &ColorClasses) -> (ThresholdTable, ColorClasses, Vec<&'static str>) {
    let mut field_index_of_file_class = [FieldColor::Background.index(); 256];
    let mut missing = Vec::new();
    let mut field_classes = Vec::new();
    for class in FieldColor::ALL {
        let found = if class == FieldColor::Background { Some(0) } else { index_by_name(classes, class) };
        let Some(file_index) = found else {
            missing.push(class.name());
            field_classes.push(ColorClassSpec {
                name: class.name().to_owned(),
                display_rgb: [0, 0, 0],
                min_area: 1,
                merge_density: 1.0,
            });
            continue;
        };
        field_index_of_file_class[usize::from(file_index)] = class.index();
        let file_class = classes.get(file_index).expect("the index was found in the classes");
        field_classes.push(ColorClassSpec { name: class.name().to_owned(), ..file_class.clone() });
    }
    let mut table = table;
    for cell in table.cells_mut() {
        *cell = field_index_of_file_class[usize::from(*cell)];
    }
    (table, ColorClasses::new(field_classes), missing)
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_vision::TableBits;

    #[test]
    fn classes_are_found_by_name_and_the_table_follows() {
        let text = "0 (0 0 0) \"none\" 1 1.0\n1 (1 1 1) \"unsaturated\" 1 1.0\n2 (2 2 2) \"Green\" 5 0.5\n\
                    3 (3 3 3) \"ball\" 7 0.75\n4 (4 4 4) \"pink\" 1 1.0\n5 (5 5 5) \"sky-blue\" 1 1.0\n";
        let classes = ColorClasses::parse_col(text, Path::new("t.col")).unwrap();
        let mut table = ThresholdTable::new(TableBits::default());
        let cells: Vec<usize> = (1..=5).map(|class| table.cell_index(40 * class, 0, 0)).collect();
        for (class, &cell) in (1..=5).zip(&cells) {
            table.cells_mut()[cell] = class;
        }
        let (table, classes, missing) = in_field_order(table, &classes);
        let renumbered: Vec<u8> = cells.iter().map(|&cell| table.cells()[cell]).collect();
        let field = |class: FieldColor| class.index();
        assert_eq!(
            renumbered,
            [0, field(FieldColor::Green), field(FieldColor::Orange), field(FieldColor::Pink), field(FieldColor::Cyan)]
        );
        let orange = classes.get(FieldColor::Orange.index()).unwrap();
        assert_eq!((orange.name.as_str(), orange.min_area), ("orange", 7));
        assert_eq!(missing, ["yellow", "white", "red", "blue"]);
    }

    #[test]
    fn a_file_without_the_ball_colour_is_refused_by_name() {
        let classes =
            ColorClasses::parse_col("0 (0 0 0) \"background\" 1 1.0\n1 (1 1 1) \"pink\" 1 1.0\n", Path::new("p.col"));
        let message = check_ball_class(&classes.unwrap(), Path::new("p.col")).unwrap_err().to_string();
        assert!(message.starts_with("p.col: no class named \"orange\""), "{message}");
    }
}
