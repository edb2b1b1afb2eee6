//! `cmpack plot radial`: a robot walks between two white walls with its head scanning; every frame
//! is rendered and run through the visual sonar, and the radial model it builds from those lines and
//! its odometry is drawn like the CMPack'02 report's Figure 7.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use cmpack_sim::corridor_walk::{CorridorWalk, bin_runs};
use cmpack_sim::render::RobotAppearance;
use cmpack_vision::sonar::{SonarObjectKind, SonarParameters};
use cmpack_world::{RadialModel, RadialParameters};

use crate::output::{PNG_ONLY, check_output_path, check_picture_path, say, write_atomically};
use crate::progress::spinner;
use crate::radial_picture::{draw_radial_model, radial_key, radial_model_raster};
use crate::raster_figure::{PanelAxes, RasterFigure, RasterPanel};
use crate::values::{number_above, seed, whole_number};

/// Longest walk the command takes, seconds.
const MAX_SECONDS: f64 = 600.0;
/// How long the robot walks unless told, seconds.
const DEFAULT_SECONDS: f64 = 6.0;
/// Metres shown each side of the robot unless told.
const DEFAULT_EXTENT: f64 = 1.5;
/// The widest corridor, metres (wider than the field is long).
const MAX_CORRIDOR_WIDTH: f64 = 10.0;
/// The most metres shown each side of the robot.
const MAX_EXTENT: f64 = 10.0;

/// Plots the radial model built walking between two walls.
#[derive(Debug, Args)]
pub struct RadialPlotArgs {
    /// How long the robot walks, seconds of simulation time.
    #[arg(long, value_name = "T", default_value_t = DEFAULT_SECONDS, allow_hyphen_values = true, value_parser = number_above(0.0, MAX_SECONDS))]
    seconds: f64,
    /// Distance between the two walls, metres.
    #[arg(long, value_name = "W", default_value_t = CorridorWalk::default().corridor_width, allow_hyphen_values = true, value_parser = number_above(0.0, MAX_CORRIDOR_WIDTH))]
    corridor_width: f64,
    /// Seed of the camera noise.
    #[arg(long, default_value_t = 0, allow_hyphen_values = true, value_parser = seed)]
    seed: u64,
    /// Side of the square picture, pixels.
    #[arg(long, value_name = "PIXELS", default_value_t = 600, allow_hyphen_values = true, value_parser = whole_number::<u32>(100, 4000))]
    size: u32,
    /// Metres shown each side of the robot.
    #[arg(long, value_name = "M", default_value_t = DEFAULT_EXTENT, allow_hyphen_values = true, value_parser = number_above(0.0, MAX_EXTENT))]
    extent: f64,
    /// A sonar parameter file (TOML; see config/vision/sonar.toml) instead of the built-in defaults.
    #[arg(long, value_name = "SONAR.toml")]
    sonar_parameters: Option<PathBuf>,
    /// A radial-model parameter file (TOML; see config/world/radial.toml) instead of the built-in defaults.
    #[arg(long, value_name = "RADIAL.toml")]
    radial_parameters: Option<PathBuf>,
    /// The picture, PNG.
    #[arg(short = 'o', long = "output", value_name = "OUT.png")]
    output: PathBuf,
}

impl RadialPlotArgs {
    /// Walks, builds the model, draws it and prints what it holds.
    pub fn run(self) -> Result<()> {
        check_picture_path(&self.output, "-o", PNG_ONLY)?;
        check_output_path(&self.output, "-o")?;
        let sonar = match &self.sonar_parameters {
            Some(path) => SonarParameters::from_toml_file(path)?,
            None => SonarParameters::default(),
        };
        let radial = match &self.radial_parameters {
            Some(path) => RadialParameters::from_toml_file(path)?,
            None => RadialParameters::default(),
        };
        let walk = CorridorWalk { corridor_width: self.corridor_width, seed: self.seed, ..CorridorWalk::default() };
        let walking = spinner(&format!("walking the corridor for {} s", self.seconds))?;
        let result = walk.run(self.seconds, sonar, radial)?;
        walking.finish_and_clear();
        let picture =
            draw_radial_model(&result.model, &result.last_lines, &RobotAppearance::default(), self.size, self.extent)?;
        write_atomically(&self.output, &picture)?;
        let robot_to_field = result.robot_to_field;
        say!(
            "{} frames; robot at ({:.2}, {:.2}) m, heading {:.1} deg",
            result.frames,
            robot_to_field.x(),
            robot_to_field.y(),
            robot_to_field.theta().to_degrees()
        );
        print_model(&result.model)?;
        Ok(())
    }
}

/// The report's Figure 7 from the default walk, with its title, axes in metres and key, as PNG bytes.
pub fn default_figure_png() -> Result<Vec<u8>> {
    let walk = CorridorWalk::default();
    let result = walk.run(DEFAULT_SECONDS, SonarParameters::default(), RadialParameters::default())?;
    let raster =
        radial_model_raster(&result.model, &result.last_lines, &RobotAppearance::default(), 760, DEFAULT_EXTENT)?;
    let extent = -DEFAULT_EXTENT..DEFAULT_EXTENT;
    let figure = RasterFigure {
        title: "The radial model of a robot walking between two white walls (CMPack'02 report, Figure 7), from the live code".to_owned(),
        panels: vec![RasterPanel {
            caption: format!(
                "after {DEFAULT_SECONDS} s walking forward between walls {} m apart, head scanning; robot frame",
                walk.corridor_width
            ),
            raster,
            axes: PanelAxes {
                x: extent.clone(),
                y: extent,
                x_desc: "to the robot's right (m)".to_owned(),
                y_desc: "ahead of the robot (m)".to_owned(),
                rows_down: false,
            },
        }],
        key: radial_key(),
        key_columns: 3,
    };
    figure.png()
}

/// Per kind, how many bins hold an entry and the runs of consecutive bins (as angles in degrees).
fn print_model(model: &RadialModel) -> anyhow::Result<()> {
    for kind in SonarObjectKind::ALL {
        let runs = bin_runs(model, kind);
        if runs.is_empty() {
            continue;
        }
        let count: usize = runs.iter().map(|(_, length)| length).sum();
        let spans: Vec<String> = runs
            .iter()
            .map(|&(first, length)| {
                let from = model.bin_angle(first).to_degrees();
                let to = model.bin_angle((first + length - 1) % model.bin_count()).to_degrees();
                format!("{from:+.0}..{to:+.0} deg")
            })
            .collect();
        say!("{:<12} {count:>3} bins in {} runs: {}", kind.name(), runs.len(), spans.join(", "));
    }
    Ok(())
}
