//! The gait figure: air-phase timing per leg over two cycles, and the paws' paths in the body's
//! level frame seen from the side, drawn to PNG or SVG.

use std::path::Path;

use anyhow::{Result, anyhow};
use cmpack_aibo::Leg;
use cmpack_motion::{BodyVelocity, WalkParameters};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::commands::motion::leg_arguments::parse_triple;
use crate::commands::motion::walk_setup::WalkSetupArgs;
use crate::figure::{Figure, png_figure, png_or_svg_figure};
use crate::output::{PNG_OR_SVG, check_output_path, check_picture_path, say, write_atomically};

/// Figure size, pixels.
const SIZE: (u32, u32) = (900, 700);
/// Walking time before the paths are recorded, so that the body is at speed, seconds.
const WARM_UP: f64 = 2.0;
/// Cycles of paw path drawn.
const CYCLES_DRAWN: f64 = 2.0;
/// One colour per leg, ordered like `Leg::ALL`.
const LEG_COLOURS: [RGBColor; 4] = [RED, BLUE, GREEN, MAGENTA];

/// What the figure shows.
struct GaitFigure {
    parameters: WalkParameters,
    /// Per leg, the paw's (x, z) in the level frame, metres.
    paths: [Vec<(f64, f64)>; 4],
}

/// The velocity the paw paths are drawn at unless told: forward, left (m/s), turn (rad/s).
pub const DEFAULT_VELOCITY: &str = "0.2,0,0";

/// The figure with the default gait and velocity, as PNG bytes.
pub fn default_png() -> Result<Vec<u8>> {
    let velocity = parse_triple(DEFAULT_VELOCITY).map_err(|error| anyhow!("the default velocity: {error}"))?;
    let figure = record(velocity, &WalkSetupArgs::default())?;
    png_figure(SIZE.0, SIZE.1, |root| figure.draw(root))
}

/// Runs the engine, draws the figure and writes it.
pub fn run(output: &Path, velocity: [f64; 3], setup: &WalkSetupArgs) -> Result<()> {
    check_picture_path(output, "-o", PNG_OR_SVG)?;
    check_output_path(output, "-o")?;
    let figure = record(velocity, setup)?;
    let bytes = png_or_svg_figure(&figure, SIZE, output, "-o")?;
    write_atomically(output, &bytes)?;
    say!("figure: {}", output.display());
    Ok(())
}

impl Figure for GaitFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        draw(root.clone(), self)
    }
}

fn record(velocity: [f64; 3], setup: &WalkSetupArgs) -> Result<GaitFigure> {
    let mut engine = setup.engine()?;
    let [forward, sideways, turn] = velocity;
    engine.request(BodyVelocity::new(forward, sideways, turn));
    let frame_period = engine.settings().frame_period;
    for _ in 0..(WARM_UP / frame_period).round() as usize {
        engine.step();
    }
    let parameters = engine.parameters();
    let mut paths: [Vec<(f64, f64)>; 4] = Default::default();
    for _ in 0..(CYCLES_DRAWN * parameters.period / frame_period).round() as usize {
        let frame = engine.step();
        for (index, kinematics) in engine.kinematics().iter().enumerate() {
            let paw = frame.posture.body_to_level(kinematics.paw_in_body(frame.leg_angles[index]));
            paths[index].push((paw.x, paw.z));
        }
    }
    Ok(GaitFigure { parameters, paths })
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, figure: &GaitFigure) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let failed = |error: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("cannot draw the figure: {error:?}");
    root.fill(&WHITE).map_err(failed)?;
    let title = "Gait timing and paw paths (CMPack'02 report, Figure 12), from the live code";
    let below_title = root.titled(title, ("sans-serif", 22)).map_err(failed)?;
    let (timing_area, paths_area) = below_title.split_vertically(SIZE.1 / 3);
    let label_size = 40;

    let mut timing = ChartBuilder::on(&timing_area);
    timing.margin(15).x_label_area_size(label_size).y_label_area_size(label_size);
    timing.caption("paws in the air over two walk cycles", ("sans-serif", 18));
    let mut timing = timing.build_cartesian_2d(0.0..2.0, -0.5..3.5).map_err(failed)?;
    let row_of = |index: usize| 3.0 - index as f64;
    let mut timing_mesh = timing.configure_mesh();
    timing_mesh.disable_y_mesh();
    timing_mesh.x_desc("cycle").y_labels(5).y_label_formatter(&|value: &f64| {
        let row = value.round();
        if (value - row).abs() > 1e-6 || !(0.0..=3.0).contains(&row) {
            return String::new();
        }
        Leg::ALL[3 - row as usize].name().to_owned()
    });
    timing_mesh.draw().map_err(failed)?;
    timing.draw_series(std::iter::once(Rectangle::new([(0.0, -0.5), (2.0, 3.5)], BLACK))).map_err(failed)?;
    for (index, leg) in Leg::ALL.into_iter().enumerate() {
        let parameters = figure.parameters.leg(leg);
        let air = figure.parameters.air_fraction(leg);
        let bars = (-1..2).map(|cycle| {
            let start = f64::from(cycle) + parameters.lift_time;
            let row = row_of(index);
            Rectangle::new(
                [(start.max(0.0), row - 0.3), ((start + air).clamp(0.0, 2.0), row + 0.3)],
                LEG_COLOURS[index].filled(),
            )
        });
        timing.draw_series(bars).map_err(failed)?;
    }

    let (x_range, z_range) = path_ranges(figure);
    let (x_range_start, x_range_end) = (x_range.start, x_range.end);
    let mut paths = ChartBuilder::on(&paths_area);
    paths.margin(15).x_label_area_size(label_size).y_label_area_size(label_size + 20);
    paths.caption("paw paths seen from the side (level frame, metres)", ("sans-serif", 18));
    let mut paths = paths.build_cartesian_2d(x_range, z_range).map_err(failed)?;
    let mut paths_mesh = paths.configure_mesh();
    paths_mesh.x_desc("x forward (m)").y_desc("z up (m)");
    paths_mesh.draw().map_err(failed)?;
    let (x_start, x_end) = (x_range_start, x_range_end);
    paths.draw_series(std::iter::once(PathElement::new(vec![(x_start, 0.0), (x_end, 0.0)], BLACK))).map_err(failed)?;
    for (index, leg) in Leg::ALL.into_iter().enumerate() {
        // A left paw walks the path of the right one beside it: the left paws' paths are drawn as a
        // wide track of dots (one a frame) underneath, the right paws' as lines over them, so that both show.
        let colour = LEG_COLOURS[index];
        if leg.is_right() {
            let path = PathElement::new(figure.paths[index].clone(), colour.stroke_width(1));
            let series = paths.draw_series(std::iter::once(path)).map_err(failed)?;
            series
                .label(leg.name())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(1)));
        } else {
            let dots = figure.paths[index].iter().map(|&point| Circle::new(point, 4, colour.filled()));
            let series = paths.draw_series(dots).map_err(failed)?;
            series.label(leg.name()).legend(move |(x, y)| Circle::new((x + 10, y), 4, colour.filled()));
        }
    }
    paths
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperMiddle)
        .border_style(BLACK)
        .background_style(WHITE)
        .draw()
        .map_err(failed)?;
    root.present().map_err(failed)?;
    Ok(())
}

/// The x and z ranges that hold every path, with a margin.
fn path_ranges(figure: &GaitFigure) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
    let points = figure.paths.iter().flatten();
    let (mut x_min, mut x_max, mut z_max) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for &(x, z) in points {
        (x_min, x_max, z_max) = (x_min.min(x), x_max.max(x), z_max.max(z));
    }
    if !x_min.is_finite() {
        (x_min, x_max) = (-0.1, 0.1);
    }
    let margin = 0.01;
    ((x_min - margin)..(x_max + margin), (-0.005)..(z_max + 0.005))
}
