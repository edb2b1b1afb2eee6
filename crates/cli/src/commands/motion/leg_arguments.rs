//! Command-line values shared by the motion commands: a leg name and comma-separated triples.

use cmpack_aibo::Leg;

/// Parses `lf`, `rf`, `lh` or `rh`.
pub fn parse_leg(text: &str) -> Result<Leg, String> {
    Leg::from_name(text).ok_or_else(|| format!("`{text}` is not a leg (expected lf, rf, lh or rh)"))
}

/// Parses `A,B,C` into three finite numbers.
pub fn parse_triple(text: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let [a, b, c] = parts.as_slice() else {
        return Err(format!("`{text}` is not three comma-separated numbers"));
    };
    let number = |part: &str| {
        part.parse::<f64>()
            .ok()
            .filter(|value| value.is_finite())
            .ok_or_else(|| format!("`{part}` in `{text}` is not a finite number"))
    };
    Ok([number(a)?, number(b)?, number(c)?])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triples_need_three_finite_numbers() {
        assert_eq!(parse_triple("0.1,-0.05, -0.1"), Ok([0.1, -0.05, -0.1]));
        assert!(parse_triple("0.1,0.2").unwrap_err().contains("three"));
        assert!(parse_triple("0.1,inf,0").unwrap_err().contains("`inf`"));
        assert!(parse_leg("lx").unwrap_err().contains("lf, rf, lh or rh"));
    }
}
