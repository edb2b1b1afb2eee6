//! `cmpack localize`: runs a localization filter over an observation log (odometry and landmarks,
//! one JSON object a line) and writes the estimate after every line.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;
use cmpack_geometry::Isometry2;
use cmpack_localization::{LandmarkMap, Start};
use serde::Serialize;

use super::filter_setup::{FilterKind, LocalizationSetupArgs};
use super::observation_log::{LogEvent, parse_observation_log};
use crate::output::{check_output_path, say, write_atomically};
use crate::values::{parse_angle, parse_metres, parse_tuple, seed};

/// Localizes from a log of odometry and landmark observations.
#[derive(Debug, Args)]
pub struct LocalizeArgs {
    /// The observation log: one JSON object a line, in time order, `{"t": T, "odometry": [dx, dy,
    /// dtheta]}` (the robot frame at the end of the step in the one at its start: metres, metres,
    /// radians, since the previous odometry line) or `{"t": T, "landmarks": [{"name": N, "range": R,
    /// "bearing": B}, ...]}` (ground distance in metres, optional; bearing from the robot's heading,
    /// radians, counter-clockwise).
    #[arg(long, value_name = "OBS.jsonl")]
    input: PathBuf,
    /// Which filter.
    #[arg(long, value_enum, default_value = "pcbl")]
    filter: FilterKind,
    /// The start pose X,Y,THETA on the carpet (metres, metres, and radians or degrees as `30deg`),
    /// known to 0.1 m and 0.1 rad; without it the start is unknown (anywhere on the carpet, facing anywhere).
    #[arg(long, value_parser = parse_start, allow_hyphen_values = true)]
    start: Option<[f64; 3]>,
    /// Seed of the particle filter's random stream.
    #[arg(long, default_value_t = 0, allow_hyphen_values = true, value_parser = seed)]
    seed: u64,
    #[command(flatten)]
    setup: LocalizationSetupArgs,
    /// Output: one JSON object per input line, the estimate after it: `{"t", "x", "y", "theta",
    /// "cov": [[xx, xy], [xy, yy]], "theta_var"}` (field frame: metres, radians, square metres,
    /// square radians).
    #[arg(short = 'o', long = "output", value_name = "EST.jsonl")]
    output: PathBuf,
}

fn parse_start(text: &str) -> Result<[f64; 3], String> {
    parse_tuple(text, "X,Y,THETA", [parse_metres, parse_metres, parse_angle])
}

/// One estimate line.
#[derive(Debug, Serialize)]
struct EstimateLine {
    t: f64,
    x: f64,
    y: f64,
    theta: f64,
    cov: [[f64; 2]; 2],
    theta_var: f64,
}

/// The deviations a given start is known to within.
const START_POSITION_DEVIATION: f64 = 0.1;
/// See [`START_POSITION_DEVIATION`], radians.
const START_HEADING_DEVIATION: f64 = 0.1;

impl LocalizeArgs {
    /// Reads the log, runs the filter, writes the estimates.
    pub fn run(self) -> Result<()> {
        self.setup.check_used_by(self.filter == FilterKind::Particles)?;
        check_output_path(&self.output, "-o")?;
        if self.output.canonicalize().ok().is_some_and(|output| self.input.canonicalize().ok() == Some(output)) {
            bail!("-o {}: is the input log; write the estimates elsewhere", self.output.display());
        }
        let setup = self.setup.load()?;
        let text =
            std::fs::read_to_string(&self.input).with_context(|| format!("{}: cannot read", self.input.display()))?;
        let log = parse_observation_log(&text, &self.input, &LandmarkMap::from_field(&setup.field))?;
        let start = match self.start {
            Some([x, y, _]) if !setup.field.contains(x, y) => {
                bail!(
                    "--start {x},{y}: not on the carpet (x within +-{}, y within +-{} m)",
                    setup.field.half_length(),
                    setup.field.half_width()
                )
            }
            Some([x, y, theta]) => Start::Known {
                robot_to_field: Isometry2::new(x, y, theta),
                position_deviation: START_POSITION_DEVIATION,
                heading_deviation: START_HEADING_DEVIATION,
            },
            None => Start::Unknown,
        };
        let mut filter = setup.filter(self.filter, start, self.seed);
        let mut output = Vec::new();
        for line in &log {
            match &line.event {
                LogEvent::Odometry(odometry) => filter.motion_update(odometry),
                LogEvent::Landmarks(observations) => filter.sensor_update(observations),
            }
            let estimate = filter.estimate();
            let covariance = estimate.position.covariance;
            let record = EstimateLine {
                t: line.t,
                x: estimate.position.mean.x,
                y: estimate.position.mean.y,
                theta: estimate.heading,
                cov: [[covariance[(0, 0)], covariance[(0, 1)]], [covariance[(1, 0)], covariance[(1, 1)]]],
                theta_var: estimate.heading_variance,
            };
            serde_json::to_writer(&mut output, &record)?;
            output.push(b'\n');
        }
        write_atomically(&self.output, &output)?;
        if let Some(last) = log.last() {
            let estimate = filter.estimate();
            say!(
                "{} line{}, {} filter; at t = {} s: x {:.3} m, y {:.3} m, theta {:.1} deg (deviations {:.3} m, {:.1} deg)",
                log.len(),
                if log.len() == 1 { "" } else { "s" },
                self.filter.name(),
                last.t,
                estimate.position.mean.x,
                estimate.position.mean.y,
                estimate.heading.to_degrees(),
                estimate.position.ellipse_axes().major_deviation,
                estimate.heading_variance.sqrt().to_degrees()
            );
        } else {
            say!("the log holds no lines; wrote an empty estimate file");
        }
        Ok(())
    }
}
