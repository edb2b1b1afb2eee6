//! Parsers for command-line values: whole numbers and decimals within a range, angles in radians
//! or with a `deg` suffix, comma-separated tuples, field-frame points and robots. Each parser's error says
//! what is expected, in words; clap puts the flag and the value given in front of it.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use cmpack_sim::referee::TeamSide;
use cmpack_sim::simulated_match::PlayerId;

/// A value parser for clap (`value_parser = whole_number::<u32>(1, 100)`): a whole number from
/// `min` to `max`, as the type `T` (whose range must hold `max`).
pub fn whole_number<T>(min: u64, max: u64) -> impl Fn(&str) -> Result<T, String> + Clone + Send + Sync + 'static
where
    T: TryFrom<u64> + Clone + Send + Sync + 'static,
{
    move |text| {
        let expected = || format!("expected a whole number from {min} to {max}");
        let value: u64 = text.trim().parse().map_err(|_| expected())?;
        if !(min..=max).contains(&value) {
            return Err(expected());
        }
        T::try_from(value).map_err(|_| expected())
    }
}

/// A value parser for clap: a whole number from 0 up, as a seed.
pub fn seed(text: &str) -> Result<u64, String> {
    whole_number(0, u64::MAX)(text)
}

/// A value parser for clap: a finite number more than `above` and at most `max`.
pub fn number_above(above: f64, max: f64) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync + 'static {
    move |text| {
        parse_finite(text)
            .filter(|value| *value > above && *value <= max)
            .ok_or_else(|| format!("expected a number more than {above} and at most {max}"))
    }
}

/// A value parser for clap: a finite number from `min` to `max`.
pub fn number_within(min: f64, max: f64) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync + 'static {
    move |text| {
        parse_finite(text)
            .filter(|value| (min..=max).contains(value))
            .ok_or_else(|| format!("expected a number from {min} to {max}"))
    }
}

/// The finite number `text` spells, if it spells one.
fn parse_finite(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|value| value.is_finite())
}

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

/// A robot named as `TEAM:PLAYER` (`home` or `away`, 1 to 4).
pub fn parse_player(text: &str) -> Result<PlayerId, String> {
    let expected =
        || format!("expected TEAM:PLAYER, with TEAM home or away and PLAYER 1 to 4 (e.g. home:3), got {text:?}");
    let (team, player) = text.split_once(':').ok_or_else(expected)?;
    let team = TeamSide::BOTH.into_iter().find(|side| side.name() == team).ok_or_else(expected)?;
    let player = player.parse::<u8>().ok().filter(|player| (1..=4).contains(player)).ok_or_else(expected)?;
    Ok(PlayerId { team, player })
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
    fn numbers_out_of_range_say_what_is_expected() {
        let frames = whole_number::<u32>(1, 1000);
        assert_eq!(frames("25").unwrap(), 25);
        for bad in ["-8", "0", "1001", "2.5", "many", ""] {
            assert_eq!(frames(bad).unwrap_err(), "expected a whole number from 1 to 1000", "{bad}");
        }
        assert_eq!(seed("18446744073709551615").unwrap(), u64::MAX);
        assert!(seed("-1").unwrap_err().contains("whole number from 0"));
        let seconds = number_above(0.0, 3600.0);
        assert_eq!(seconds("1.5").unwrap(), 1.5);
        for bad in ["0", "-1", "3601", "nan", "inf", "soon"] {
            assert_eq!(seconds(bad).unwrap_err(), "expected a number more than 0 and at most 3600", "{bad}");
        }
        assert_eq!(number_within(0.0, 1.0)("1").unwrap(), 1.0);
        assert!(number_within(0.0, 1.0)("1.5").unwrap_err().contains("from 0 to 1"));
    }

    #[test]
    fn tuples_need_the_right_count() {
        assert_eq!(parse_tuple("1,2", "X,Y", [parse_metres, parse_metres]).unwrap(), [1.0, 2.0]);
        let error = parse_tuple("1,2,3", "X,Y", [parse_metres, parse_metres]).unwrap_err();
        assert!(error.contains("X,Y") && error.contains("1,2,3"), "{error}");
    }
}
