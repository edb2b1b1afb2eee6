//! Parsers for command-line values: angles in radians or with a `deg` suffix, comma-separated
//! tuples, and field-frame points.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;

/// An angle: radians, or degrees when written with a `deg` suffix (`30deg`); normalised by the caller where needed.
pub fn parse_angle(text: &str) -> Result<f64, String> {
    let trimmed = text.trim();
    let (number, in_degrees) = match trimmed.strip_suffix("deg") {
        Some(number) => (number.trim(), true),
        None => (trimmed, false),
    };
    let value: f64 =
        number.parse().map_err(|_| format!("`{text}` is not an angle (radians, or degrees as `30deg`)"))?;
    if !value.is_finite() {
        return Err(format!("`{text}` is not a finite angle"));
    }
    Ok(if in_degrees { value.to_radians() } else { value })
}

/// A length in metres.
pub fn parse_metres(text: &str) -> Result<f64, String> {
    let value: f64 = text.trim().parse().map_err(|_| format!("`{text}` is not a number of metres"))?;
    if value.is_finite() { Ok(value) } else { Err(format!("`{text}` is not a finite number of metres")) }
}

/// A parser of one number from its text.
pub type NumberParser = fn(&str) -> Result<f64, String>;

/// Exactly `N` comma-separated parts of `text`, each parsed by its own parser.
pub fn parse_tuple<const N: usize>(text: &str, what: &str, parsers: [NumberParser; N]) -> Result<[f64; N], String> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != N {
        return Err(format!("`{text}`: expected {what} ({N} values separated by commas)"));
    }
    let mut values = [0.0; N];
    for ((value, part), parser) in values.iter_mut().zip(&parts).zip(parsers) {
        *value = parser(part)?;
    }
    Ok(values)
}

/// Parses head angles `TILT,PAN,ROLL` (radians, or degrees with a `deg` suffix).
pub fn parse_head(text: &str) -> Result<[f64; 3], String> {
    parse_tuple(text, "TILT,PAN,ROLL", [parse_angle, parse_angle, parse_angle])
}

/// Parses a field-frame point `X,Y` (metres).
pub fn parse_field_point(text: &str) -> Result<Point2<FieldFrame>, String> {
    let [x, y] = parse_tuple(text, "X,Y", [parse_metres, parse_metres])?;
    Ok(Point2::new(x, y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_take_radians_or_degrees() {
        assert_eq!(parse_angle("0.5").unwrap(), 0.5);
        assert!((parse_angle("-30deg").unwrap() + std::f64::consts::PI / 6.0).abs() < 1e-12);
        assert!(parse_angle("thirty").unwrap_err().contains("thirty"));
        assert!(parse_angle("inf").is_err());
    }

    #[test]
    fn tuples_need_the_right_count() {
        assert_eq!(parse_tuple("1,2", "X,Y", [parse_metres, parse_metres]).unwrap(), [1.0, 2.0]);
        let error = parse_tuple("1,2,3", "X,Y", [parse_metres, parse_metres]).unwrap_err();
        assert!(error.contains("X,Y") && error.contains("1,2,3"), "{error}");
    }
}
