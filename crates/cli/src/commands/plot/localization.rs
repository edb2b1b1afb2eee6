//! `cmpack plot localization`: the CMPack'02 report's Figure 8 from the live PCBL code. A robot with
//! a prior belief measures a range to one landmark and a bearing to another; the range makes a
//! circle and the bearing a line; PCBL stands in for each by a Gaussian where it comes nearest the
//! prior; the prior and the two Gaussians combine into the estimate.

use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::Args;
use cmpack_field::Field;
use cmpack_geometry::frames::Field as FieldFrame;
use cmpack_geometry::{Gaussian2, Isometry2, Point2};
use cmpack_localization::pcbl::constraints::predicted_bearing;
use cmpack_localization::{
    LandmarkMap, LandmarkObservation, Localizer, MotionModel, ObservationModel, Pcbl, PcblParameters, Start,
};
use plotters::prelude::*;

use crate::field_chart::{
    FieldChart, FieldView, draw_field, draw_legend, draw_paths, ellipse, field_chart, robot_triangle,
};
use crate::figure::{drawing, png_figure};
use crate::output::{PNG_ONLY, check_output_path, check_picture_path, say, write_atomically};

/// Draws the report's Figure 8 from the live code.
#[derive(Debug, Args)]
pub struct LocalizationPlotArgs {
    /// The picture, PNG.
    #[arg(short = 'o', long = "output", value_name = "FIG.png")]
    output: PathBuf,
}

/// The figure's situation: where the robot truly is, what it believed before, and what it measured.
struct Situation {
    field: Field,
    truth: Isometry2<cmpack_geometry::frames::Robot, FieldFrame>,
    prior: Start,
    range_landmark: (usize, Point2<FieldFrame>, String),
    bearing_landmark: (usize, Point2<FieldFrame>, String),
}

impl Situation {
    fn new() -> Result<Self> {
        let field = Field::default();
        let map = LandmarkMap::from_field(&field);
        let landmark = |name: &str| -> Result<(usize, Point2<FieldFrame>, String)> {
            let Some(id) = map.find(name) else { bail!("the default field has no landmark {name}") };
            Ok((id, map.get(id).map(|landmark| landmark.position).unwrap_or_default(), name.to_owned()))
        };
        Ok(Self {
            truth: Isometry2::new(0.2, -0.5, 0.35),
            prior: Start::Known {
                robot_to_field: Isometry2::new(0.5, -0.25, 0.3),
                position_deviation: 0.45,
                heading_deviation: 0.05,
            },
            range_landmark: landmark("attacked-goal-left-edge")?,
            bearing_landmark: landmark("attacked-left")?,
            field,
        })
    }

    /// The range measured to the first landmark and the bearing to the second, exactly.
    fn observations(&self) -> [LandmarkObservation; 2] {
        let position = self.truth.origin();
        let bearing_to = |landmark: Point2<FieldFrame>| predicted_bearing(landmark, position, self.truth.theta());
        let (range_id, range_at, _) = &self.range_landmark;
        let (bearing_id, bearing_at, _) = &self.bearing_landmark;
        [
            LandmarkObservation {
                landmark: *range_id,
                range: Some(range_at.distance(&position)),
                bearing: bearing_to(*range_at),
            },
            LandmarkObservation { landmark: *bearing_id, range: None, bearing: bearing_to(*bearing_at) },
        ]
    }
}

/// What the figure shows, computed by PCBL's own code.
struct Constraints {
    prior: Gaussian2<FieldFrame>,
    circle: Gaussian2<FieldFrame>,
    line: Gaussian2<FieldFrame>,
    combined: Gaussian2<FieldFrame>,
    range: f64,
    sight_angle: f64,
}

fn constraints(situation: &Situation) -> Result<Constraints> {
    let filter = Pcbl::new(
        &situation.field,
        ObservationModel::default(),
        MotionModel::default(),
        PcblParameters::default(),
        situation.prior,
    );
    let prior = filter.estimate();
    let [range_observation, bearing_observation] = situation.observations();
    let (Some((Some(circle), _)), Some((_, line))) =
        (filter.constraints_of(&range_observation), filter.constraints_of(&bearing_observation))
    else {
        bail!("PCBL made no constraint of the figure's observations");
    };
    let Some(combined) = prior.position.fuse(&circle).and_then(|estimate| estimate.fuse(&line)) else {
        bail!("the figure's Gaussians do not combine");
    };
    Ok(Constraints {
        prior: prior.position,
        circle,
        line,
        combined,
        range: range_observation.range.unwrap_or_default(),
        sight_angle: prior.heading + bearing_observation.bearing,
    })
}

/// The part of the field the panels show.
const VIEW: FieldView = FieldView { x: -0.9..2.5, y: -1.6..1.7 };

impl LocalizationPlotArgs {
    /// Draws the four panels and writes the PNG.
    pub fn run(self) -> Result<()> {
        check_picture_path(&self.output, "-o", PNG_ONLY)?;
        check_output_path(&self.output, "-o")?;
        let figure = ConstraintsFigure::new()?;
        write_atomically(&self.output, &figure.png()?)?;
        say!("{}", figure.summary());
        Ok(())
    }
}

/// The report's Figure 8: the situation, and what PCBL makes of it.
pub struct ConstraintsFigure {
    situation: Situation,
    shown: Constraints,
}

impl ConstraintsFigure {
    /// Runs PCBL's code on the figure's situation.
    pub fn new() -> Result<Self> {
        let situation = Situation::new()?;
        let shown = constraints(&situation)?;
        Ok(Self { situation, shown })
    }

    /// The four panels as PNG bytes.
    pub fn png(&self) -> Result<Vec<u8>> {
        let (situation, shown) = (&self.situation, &self.shown);
        png_figure(1200, 1240, |root| {
            let title = "PCBL's constraints (the CMPack'02 report's Figure 8), from the live code";
            let root = drawing(root.titled(title, ("sans-serif", 22)), "the title")?;
            let panels = root.split_evenly((2, 2));
            let titles = [
                "1. A range to one landmark, a bearing to another",
                "2. The range's circle and the bearing's line",
                "3. Gaussians where they come nearest the prior",
                "4. The prior and both combined: a compromise",
            ];
            for (index, (panel, title)) in panels.iter().zip(titles).enumerate() {
                let mut chart = field_chart(panel, title, &VIEW)?;
                draw_field(&mut chart, &situation.field)?;
                draw_panel(&mut chart, index, situation, shown)?;
            }
            Ok(())
        })
    }

    /// One line: the prior's spread, the estimate and the truth.
    pub fn summary(&self) -> String {
        let (situation, shown) = (&self.situation, &self.shown);
        let axes = shown.combined.ellipse_axes();
        format!(
            "prior deviation {:.3} m; combined estimate ({:.3}, {:.3}) m, deviations {:.3} x {:.3} m; truth ({:.3}, {:.3}) m",
            shown.prior.ellipse_axes().major_deviation,
            shown.combined.mean.x,
            shown.combined.mean.y,
            axes.major_deviation,
            axes.minor_deviation,
            situation.truth.x(),
            situation.truth.y()
        )
    }
}

fn draw_panel<'a, 'b: 'a>(
    chart: &mut FieldChart<'a, 'b>,
    panel: usize,
    situation: &Situation,
    shown: &Constraints,
) -> Result<()> {
    let (blue, red, grey, green) =
        (RGBColor(30, 80, 200), RGBColor(200, 40, 40), RGBColor(90, 90, 90), RGBColor(0, 140, 60));
    let (_, range_at, range_name) = &situation.range_landmark;
    let (_, bearing_at, bearing_name) = &situation.bearing_landmark;
    let truth = situation.truth;
    draw_paths(chart, &VIEW, &[ellipse(&shown.prior, 1.0)], grey.stroke_width(2), Some("prior belief (1 deviation)"))?;
    let robot = robot_triangle(truth.x(), truth.y(), truth.theta(), 0.2);
    drawing(
        chart.draw_series([Polygon::new(robot, BLACK.filled())]).map(|series| {
            series
                .label("true pose")
                .legend(|(x, y)| Polygon::new(vec![(x + 14, y), (x, y - 6), (x, y + 6)], BLACK.filled()))
        }),
        "the robot",
    )?;
    // Labels placed inside the view: the goal edge's to its left, below the goal; the marker's below it.
    for (at, name, offset) in [(range_at, range_name, (-175, 40)), (bearing_at, bearing_name, (-45, 14))] {
        drawing(
            chart.draw_series([EmptyElement::at((at.x, at.y)) + Text::new(name.clone(), offset, ("sans-serif", 14))]),
            "a landmark's name",
        )?;
    }
    let from_robot = |to: &Point2<FieldFrame>| line((truth.x(), truth.y()), (to.x, to.y));
    match panel {
        0 => {
            let range_label = format!("range to {range_name}");
            let bearing_label = format!("bearing to {bearing_name}");
            draw_paths(chart, &VIEW, &[from_robot(range_at)], blue.stroke_width(2), Some(&range_label))?;
            draw_paths(chart, &VIEW, &[from_robot(bearing_at)], red.stroke_width(2), Some(&bearing_label))?;
        }
        1 => {
            let circle: Vec<(f64, f64)> = (0..=720)
                .map(|step| {
                    let angle = f64::from(step) * std::f64::consts::TAU / 720.0;
                    (range_at.x + shown.range * angle.cos(), range_at.y + shown.range * angle.sin())
                })
                .collect();
            let back = (bearing_at.x - 6.0 * shown.sight_angle.cos(), bearing_at.y - 6.0 * shown.sight_angle.sin());
            draw_paths(chart, &VIEW, &[circle], blue.stroke_width(2), Some("range: circle around its landmark"))?;
            draw_paths(
                chart,
                &VIEW,
                &[line((bearing_at.x, bearing_at.y), back)],
                red.stroke_width(2),
                Some("bearing: line through its landmark"),
            )?;
        }
        2 => {
            let (circle, sight) = (&shown.circle, &shown.line);
            draw_paths(
                chart,
                &VIEW,
                &[ellipse(circle, 1.0), ellipse(circle, 2.0)],
                blue.stroke_width(2),
                Some("range Gaussian (1 and 2 deviations)"),
            )?;
            draw_paths(
                chart,
                &VIEW,
                &[ellipse(sight, 1.0), ellipse(sight, 2.0)],
                red.stroke_width(2),
                Some("bearing Gaussian (1 and 2 deviations)"),
            )?;
        }
        _ => {
            let combined = shown.combined;
            draw_paths(
                chart,
                &VIEW,
                &[ellipse(&combined, 1.0), ellipse(&combined, 2.0)],
                green.stroke_width(3),
                Some("combined estimate (1 and 2 deviations)"),
            )?;
            drawing(
                chart.draw_series([Cross::new((combined.mean.x, combined.mean.y), 6, green.stroke_width(2))]).map(
                    |series| {
                        series
                            .label("its mean: the estimate")
                            .legend(move |(x, y)| Cross::new((x + 9, y), 5, green.stroke_width(2)))
                    },
                ),
                "the estimate's mean",
            )?;
        }
    }
    draw_legend(chart)
}

/// A straight line from `from` to `to`, finely sampled so that clipping keeps all of it that is in view.
fn line(from: (f64, f64), to: (f64, f64)) -> Vec<(f64, f64)> {
    (0..=400)
        .map(|step| {
            let fraction = f64::from(step) / 400.0;
            (from.0 + (to.0 - from.0) * fraction, from.1 + (to.1 - from.1) * fraction)
        })
        .collect()
}
