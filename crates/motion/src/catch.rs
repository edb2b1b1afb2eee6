//! A trap script's catch: when in the script the lowered head closes on a ball between the front
//! legs, so that the ball is held under the chin from then on. A script names it on a line of its
//! own: `catch TIME` (seconds from the start), e.g. `catch 0.2`.

/// The moment a trap closes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Catch {
    /// Seconds from the script's start.
    pub time: f64,
}

impl Catch {
    /// The catch of a script line's words after `catch`, or a message saying what is wrong.
    pub fn parse(words: &[&str]) -> Result<Catch, String> {
        let [time] = words else {
            return Err(format!("expected `catch TIME`, found {} values", words.len()));
        };
        match time.parse::<f64>() {
            Ok(time) if time.is_finite() && time >= 0.0 => Ok(Catch { time }),
            _ => Err(format!("time `{time}` is not a number of seconds, zero or more")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_catch_line_names_its_time() {
        assert_eq!(Catch::parse(&["0.2"]), Ok(Catch { time: 0.2 }));
        assert!(Catch::parse(&["-1"]).unwrap_err().contains("`-1`"));
        assert!(Catch::parse(&["0.2", "head"]).unwrap_err().contains("found 2"));
        assert!(Catch::parse(&[]).unwrap_err().contains("found 0"));
    }
}
