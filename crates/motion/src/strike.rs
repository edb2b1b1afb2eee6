//! A kick script's strike: when in the script the kicking part meets the ball, which part it is
//! (a front paw, or the head), and where and how fast the ball goes when it does. A script names
//! it on a line of its own: `strike TIME PARTS DIRECTION SPEED`, e.g. `strike 0.47 lf,rf 0 1.6`
//! (seconds from the start; `lf`, `rf` or `head`, comma-separated; radians from the robot's
//! heading, counter-clockwise; metres a second).

use cmpack_aibo::Leg;

/// What strikes the ball.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StrikingPart {
    /// A leg's paw.
    Paw(Leg),
    /// The head.
    Head,
}

/// A kick's moment of contact and what it does to the ball.
#[derive(Debug, Clone, PartialEq)]
pub struct Strike {
    /// Seconds from the script's start.
    pub time: f64,
    /// The parts that strike (the ball is struck by whichever reaches it).
    pub parts: Vec<StrikingPart>,
    /// The ball's direction after the strike, radians from the robot's heading.
    pub direction: f64,
    /// The ball's speed after the strike, m/s.
    pub speed: f64,
}

impl Strike {
    /// The strike of a script line's words after `strike`, or a message saying what is wrong.
    pub fn parse(words: &[&str]) -> Result<Strike, String> {
        let [time, parts, direction, speed] = words else {
            return Err(format!("expected `strike TIME PARTS DIRECTION SPEED`, found {} values", words.len()));
        };
        let number = |word: &str, what: &str| {
            word.parse::<f64>()
                .ok()
                .filter(|value| value.is_finite())
                .ok_or_else(|| format!("{what} `{word}` is not a finite number"))
        };
        let parts = parts
            .split(',')
            .map(|part| match part {
                "head" => Ok(StrikingPart::Head),
                leg => Leg::from_name(leg)
                    .map(StrikingPart::Paw)
                    .ok_or_else(|| format!("striking part `{leg}`: expected lf, rf, lh, rh or head")),
            })
            .collect::<Result<Vec<_>, _>>()?;
        let (time, speed) = (number(time, "time")?, number(speed, "speed")?);
        if time < 0.0 || speed < 0.0 {
            return Err("the time and the speed must not be negative".to_owned());
        }
        Ok(Strike { time, parts, direction: number(direction, "direction")?, speed })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_strike_line_names_its_time_parts_direction_and_speed() {
        let strike = Strike::parse(&["0.47", "lf,rf", "0", "1.6"]).unwrap();
        assert_eq!(strike.parts, [StrikingPart::Paw(Leg::Lf), StrikingPart::Paw(Leg::Rf)]);
        assert_eq!((strike.time, strike.direction, strike.speed), (0.47, 0.0, 1.6));
        assert_eq!(Strike::parse(&["0.4", "head", "-1.57", "0.8"]).unwrap().parts, [StrikingPart::Head]);
        assert!(Strike::parse(&["0.4", "tail", "0", "1"]).unwrap_err().contains("`tail`"));
        assert!(Strike::parse(&["0.4", "lf", "0"]).unwrap_err().contains("found 3"));
        assert!(Strike::parse(&["0.4", "lf", "x", "1"]).unwrap_err().contains("direction"));
    }
}
