//! The observation log `cmpack localize` reads: one JSON object per line, in time order, each
//! either `{"t": T, "odometry": [dx, dy, dtheta]}` (robot frame, since the previous odometry line)
//! or `{"t": T, "landmarks": [{"name": N, "range": R, "bearing": B}, ...]}` (`range` optional).
//! Blank lines are skipped. Every fault names the file, the line and what was expected.

use std::path::Path;

use anyhow::{Result, bail};
use cmpack_localization::{
    LandmarkMap, LandmarkObservation, MAX_LANDMARK_RANGE, MAX_ODOMETRY_STEP, Odometry, is_plausible_step,
};
use serde_json::{Map, Value};

/// What one line says.
#[derive(Debug, Clone, PartialEq)]
pub enum LogEvent {
    /// The robot moved.
    Odometry(Odometry),
    /// The robot saw these landmarks in one camera frame.
    Landmarks(Vec<LandmarkObservation>),
}

/// One line of the log.
#[derive(Debug, Clone, PartialEq)]
pub struct LogLine {
    /// Its 1-based line number in the file.
    pub line: usize,
    /// Its time, seconds.
    pub t: f64,
    /// What it says.
    pub event: LogEvent,
}

/// Parses the whole log at `path`, whose text is `text`, against the landmark names of `map`.
pub fn parse_observation_log(text: &str, path: &Path, map: &LandmarkMap) -> Result<Vec<LogLine>> {
    let mut lines = Vec::new();
    let mut previous_time = f64::NEG_INFINITY;
    for (index, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let at = || format!("{}:{}", path.display(), index + 1);
        let parsed = parse_line(line, map).map_err(|message| anyhow::anyhow!("{}: {message}", at()))?;
        if parsed.0 < previous_time {
            bail!(
                "{}: t = {} is before the previous line's t = {previous_time}: lines must be in time order",
                at(),
                parsed.0
            );
        }
        previous_time = parsed.0;
        lines.push(LogLine { line: index + 1, t: parsed.0, event: parsed.1 });
    }
    Ok(lines)
}

fn parse_line(line: &str, map: &LandmarkMap) -> Result<(f64, LogEvent), String> {
    let value: Value = serde_json::from_str(line).map_err(|error| format!("not JSON: {error}"))?;
    let Value::Object(object) = value else {
        return Err("expected a JSON object {\"t\": ..., \"odometry\" or \"landmarks\": ...}".to_owned());
    };
    for key in object.keys() {
        if !["t", "odometry", "landmarks"].contains(&key.as_str()) {
            return Err(format!("unknown key `{key}`: expected `t` and one of `odometry`, `landmarks`"));
        }
    }
    let t = finite(object.get("t").ok_or("missing `t` (the time, seconds)")?, "`t`")?;
    let event = match (object.get("odometry"), object.get("landmarks")) {
        (Some(odometry), None) => LogEvent::Odometry(parse_odometry(odometry)?),
        (None, Some(landmarks)) => LogEvent::Landmarks(parse_landmarks(landmarks, map)?),
        (Some(_), Some(_)) => return Err("a line holds `odometry` or `landmarks`, not both".to_owned()),
        (None, None) => return Err("missing `odometry` ([dx, dy, dtheta]) or `landmarks` ([{...}])".to_owned()),
    };
    Ok((t, event))
}

fn finite(value: &Value, what: &str) -> Result<f64, String> {
    match value.as_f64() {
        Some(number) if number.is_finite() => Ok(number),
        _ => Err(format!("{what} = {value}: expected a finite number")),
    }
}

fn parse_odometry(value: &Value) -> Result<Odometry, String> {
    let parts = value.as_array().filter(|parts| parts.len() == 3).ok_or_else(|| {
        format!("`odometry` = {value}: expected [dx, dy, dtheta] (metres, metres, radians in the robot frame)")
    })?;
    let [dx, dy, dtheta] = [0, 1, 2].map(|index| finite(&parts[index], &format!("`odometry[{index}]`")));
    let odometry = Odometry::new(dx?, dy?, dtheta?);
    if !is_plausible_step(&odometry) {
        return Err(format!(
            "`odometry` = {value}: a step longer than {MAX_ODOMETRY_STEP} m; expected the motion since the previous odometry line"
        ));
    }
    Ok(odometry)
}

fn parse_landmarks(value: &Value, map: &LandmarkMap) -> Result<Vec<LandmarkObservation>, String> {
    let entries = value
        .as_array()
        .ok_or_else(|| format!("`landmarks` = {value}: expected a list of {{\"name\", \"range\", \"bearing\"}}"))?;
    entries.iter().enumerate().map(|(index, entry)| parse_landmark(entry, index, map)).collect()
}

fn parse_landmark(value: &Value, index: usize, map: &LandmarkMap) -> Result<LandmarkObservation, String> {
    let what = format!("`landmarks[{index}]`");
    let object: &Map<String, Value> =
        value.as_object().ok_or_else(|| format!("{what} = {value}: expected {{\"name\", \"range\", \"bearing\"}}"))?;
    for key in object.keys() {
        if !["name", "range", "bearing"].contains(&key.as_str()) {
            return Err(format!("{what}: unknown key `{key}`: expected `name`, `range`, `bearing`"));
        }
    }
    let name = object
        .get("name")
        .and_then(Value::as_str)
        .ok_or_else(|| format!("{what}: missing `name` (a string: one of {})", map.names().join(", ")))?;
    let landmark = map
        .find(name)
        .ok_or_else(|| format!("{what}: unknown landmark `{name}`: expected one of {}", map.names().join(", ")))?;
    let range = match object.get("range") {
        None | Some(Value::Null) => None,
        Some(range) => {
            let range = finite(range, &format!("{what}.range"))?;
            if range < 0.0 {
                return Err(format!("{what}.range = {range}: a distance cannot be negative"));
            }
            if range > MAX_LANDMARK_RANGE {
                return Err(format!(
                    "{what}.range = {range}: longer than {MAX_LANDMARK_RANGE} m, not a landmark on the field"
                ));
            }
            Some(range)
        }
    };
    let bearing = finite(
        object.get("bearing").ok_or_else(|| format!("{what}: missing `bearing` (radians)"))?,
        &format!("{what}.bearing"),
    )?;
    Ok(LandmarkObservation { landmark, range, bearing: cmpack_geometry::normalize_angle(bearing) })
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_field::Field;

    fn parse(text: &str) -> Result<Vec<LogLine>> {
        parse_observation_log(text, Path::new("obs.jsonl"), &LandmarkMap::from_field(&Field::default()))
    }

    #[test]
    fn reads_odometry_and_landmark_lines_and_skips_blank_ones() {
        let text = "{\"t\": 0.0, \"odometry\": [0.01, 0, 0.02]}\n\n{\"t\": 0.04, \"landmarks\": [{\"name\": \"attacked-left\", \"range\": 1.5, \"bearing\": -0.3}, {\"name\": \"halfway-right\", \"bearing\": 1}]}\n";
        let lines = parse(text).unwrap();
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0].event, LogEvent::Odometry(Odometry::new(0.01, 0.0, 0.02)));
        assert_eq!(lines[1].line, 3);
        let LogEvent::Landmarks(landmarks) = &lines[1].event else { panic!("{:?}", lines[1]) };
        assert_eq!(landmarks[0], LandmarkObservation { landmark: 0, range: Some(1.5), bearing: -0.3 });
        assert_eq!(landmarks[1].range, None);
    }

    #[test]
    fn every_fault_names_the_line_and_what_was_expected() {
        let faults = [
            ("{\"t\": 0, \"odometry\": [0, 0, 0]}\nnot json\n", "obs.jsonl:2: not JSON"),
            (
                "{\"t\": 0, \"landmarks\": [{\"name\": \"moon\", \"bearing\": 0}]}",
                "unknown landmark `moon`: expected one of attacked-left",
            ),
            ("{\"t\": 0, \"landmarks\": [{\"name\": \"attacked-left\"}]}", "missing `bearing`"),
            ("{\"odometry\": [0, 0, 0]}", "obs.jsonl:1: missing `t`"),
            ("{\"t\": 0, \"odometry\": [0, 0]}", "expected [dx, dy, dtheta]"),
            ("{\"t\": 0, \"odometry\": [0, \"x\", 0]}", "`odometry[1]` = \"x\": expected a finite number"),
            ("{\"t\": 0, \"odometry\": [0, 0, 0], \"landmarks\": []}", "not both"),
            (
                "{\"t\": 1, \"odometry\": [0, 0, 0]}\n{\"t\": 0.5, \"odometry\": [0, 0, 0]}",
                "obs.jsonl:2: t = 0.5 is before",
            ),
            ("{\"t\": 0, \"odometry\": [NaN, 0, 0]}", "obs.jsonl:1: not JSON"),
            ("{\"t\": 0, \"speed\": 1}", "unknown key `speed`"),
            ("{\"t\": 0, \"odometry\": [1e300, 0, 0]}", "a step longer than 10 m"),
            (
                "{\"t\": 0, \"landmarks\": [{\"name\": \"attacked-left\", \"range\": 150, \"bearing\": 0}]}",
                "longer than 100 m",
            ),
            (
                "{\"t\": 0, \"landmarks\": [{\"name\": \"attacked-left\", \"range\": -1, \"bearing\": 0}]}",
                "cannot be negative",
            ),
        ];
        for (text, expected) in faults {
            let message = format!("{:#}", parse(text).unwrap_err());
            assert!(message.contains(expected), "{text:?}: {message}");
        }
    }
}
