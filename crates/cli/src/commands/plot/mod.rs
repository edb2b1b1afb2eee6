//! `cmpack plot`: figures, one subcommand each.

use std::path::PathBuf;

use anyhow::Result;
use clap::Subcommand;

mod all;
mod field;
mod gait;
mod localization;
mod radial;

use all::AllPlotArgs;
use field::FieldPlotArgs;
use localization::LocalizationPlotArgs;
use radial::RadialPlotArgs;

use crate::commands::motion::leg_arguments::parse_triple;
use crate::commands::motion::walk_setup::WalkSetupArgs;

/// Which figure to draw.
#[derive(Debug, Subcommand)]
pub enum PlotKind {
    /// The gait's timing diagram (the CMPack'02 report's Figure 12: when each paw is in the air over
    /// two cycles) and the paw paths seen from the side while walking, as a labelled PNG or SVG.
    Gait {
        /// Output file, `.png` or `.svg`.
        #[arg(short, long)]
        output: PathBuf,
        /// Velocity VX,VY,W at which the paw paths are drawn: forward and left (m/s), turn (rad/s).
        #[arg(long, value_parser = parse_triple, allow_hyphen_values = true, default_value = gait::DEFAULT_VELOCITY)]
        velocity: [f64; 3],
        #[command(flatten)]
        setup: WalkSetupArgs,
    },
    /// The radial model a robot builds walking between two white walls with its head scanning (the
    /// report's Figure 7): robot box, walls seen, 0.5 m and 1 m circles, the field the last frame saw.
    Radial(RadialPlotArgs),
    /// The CMPack'02 report's Figure 8 from the live PCBL code: a range and a bearing to two
    /// landmarks, their circle and line constraints, the Gaussians fitted to them and the estimate.
    Localization(LocalizationPlotArgs),
    /// A supporter's potential field as a contour plot (the report's Figures 10 and 11) from the live
    /// code, over a scene given here, with the descent from a start if one is given.
    Field(FieldPlotArgs),
    /// The gallery: every figure of the CMPack'02 report the code draws (Figures 1, 6, 7, 8, 10, 11
    /// and 12), one PNG each with its title, axes and key, and an index.html showing them.
    All(AllPlotArgs),
}

impl PlotKind {
    /// Draws the figure.
    pub fn run(self) -> Result<()> {
        match self {
            PlotKind::Gait { output, velocity, setup } => gait::run(&output, velocity, &setup),
            PlotKind::Radial(arguments) => arguments.run(),
            PlotKind::Localization(arguments) => arguments.run(),
            PlotKind::Field(arguments) => arguments.run(),
            PlotKind::All(arguments) => arguments.run(),
        }
    }
}
