//! The picture of a supporter's potential field, like the CMPack'02 report's Figures 10 and 11:
//! filled contours over the carpet (darker is lower), the walls, goals and markers, the ball and
//! the robots, the descent's path if there is one, and beside it the colour scale and a key.

use anyhow::{Result, anyhow};
use cmpack_field::Field;
use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;

use crate::contour_bands::ContourBands;
use crate::field_chart::{FieldChart, FieldView, draw_field_markings, field_chart};
use crate::figure::{Figure, drawing};
use cmpack_behavior::potential_fields::PotentialGrid;

/// The picture's size, pixels.
pub const SIZE: (u32, u32) = (1280, 740);
/// The side panel's width (colour scale and key), pixels.
const SIDE_WIDTH: u32 = 230;
/// The field shown, with the goals and a margin, field frame, metres.
const VIEW: FieldView = FieldView { x: -2.6..2.6, y: -1.6..1.6 };
/// The ball's colour.
const BALL: RGBColor = RGBColor(255, 140, 0);
/// The primary attacker's colour.
const ATTACKER: RGBColor = RGBColor(220, 30, 30);
/// The other teammates' colour.
const TEAMMATE: RGBColor = RGBColor(90, 180, 255);
/// Size of the robots' and the ball's marks, pixels.
const MARK: i32 = 7;

/// What the picture shows, field frame, metres.
pub struct PotentialPicture<'a> {
    /// The figure's title.
    pub title: String,
    /// The chart's caption.
    pub caption: String,
    /// The field drawn.
    pub field: &'a Field,
    /// The potential, sampled over the carpet.
    pub grid: &'a PotentialGrid,
    /// The ball.
    pub ball: (f64, f64),
    /// The primary attacker.
    pub attacker: Option<(f64, f64)>,
    /// The other teammates.
    pub teammates: Vec<(f64, f64)>,
    /// A descent's path, start first.
    pub descent: Option<Vec<(f64, f64)>>,
}

impl Figure for PotentialPicture<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let bands =
            ContourBands::over(&self.grid.values).ok_or_else(|| anyhow!("the potential is nowhere a number"))?;
        drawing(root.fill(&WHITE), "the background")?;
        let area = drawing(root.titled(&self.title, ("sans-serif", 22)), "the title")?;
        let (chart_area, side) = area.split_horizontally(SIZE.0 - SIDE_WIDTH);
        let mut chart = field_chart(&chart_area, &self.caption, &VIEW)?;
        draw_bands(&mut chart, self.grid, &bands)?;
        draw_field_markings(&mut chart, self.field)?;
        self.draw_marks(&mut chart)?;
        let (scale_area, key_area) = side.split_vertically(SIZE.1 * 3 / 5);
        draw_scale(&scale_area, &bands)?;
        self.draw_key(&key_area)
    }
}

impl PotentialPicture<'_> {
    /// The robots, the ball, and the descent with its start and end.
    fn draw_marks<DB: DrawingBackend>(&self, chart: &mut FieldChart<'_, '_, DB>) -> Result<()> {
        let area = chart.plotting_area();
        for &at in &self.teammates {
            Mark::Teammate.draw(area, at)?;
        }
        if let Some(at) = self.attacker {
            Mark::Attacker.draw(area, at)?;
        }
        Mark::Ball.draw(area, self.ball)?;
        if let Some(path) = &self.descent {
            drawing(chart.draw_series([PathElement::new(path.clone(), BLACK.stroke_width(4))]), "the descent")?;
            drawing(chart.draw_series([PathElement::new(path.clone(), WHITE.stroke_width(2))]), "the descent")?;
            if let (Some(&start), Some(&end)) = (path.first(), path.last()) {
                Mark::Start.draw(chart.plotting_area(), start)?;
                Mark::End.draw(chart.plotting_area(), end)?;
            }
        }
        Ok(())
    }

    /// The key: what each mark is.
    fn draw_key<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let font = ("sans-serif", 15).into_font();
        let mut marks = vec![Mark::Ball];
        marks.extend(self.attacker.map(|_| Mark::Attacker));
        marks.extend((!self.teammates.is_empty()).then_some(Mark::Teammate));
        if self.descent.is_some() {
            marks.extend([Mark::Start, Mark::End]);
        }
        for (row, mark) in marks.into_iter().enumerate() {
            let y = 30 + 28 * row as i32;
            mark.draw(area, (30, y))?;
            drawing(area.draw(&Text::new(mark.label(), (48, y - 9), font.clone())), "the key")?;
        }
        Ok(())
    }
}

/// The carpet's cells in their bands' colours, a rectangle per run of cells of one band in a row.
fn draw_bands<DB: DrawingBackend>(
    chart: &mut FieldChart<'_, '_, DB>,
    grid: &PotentialGrid,
    bands: &ContourBands,
) -> Result<()> {
    let half = grid.spacing / 2.0;
    let mut runs = Vec::new();
    for (row, values) in grid.values.chunks(grid.columns).enumerate() {
        let mut column = 0;
        while column < values.len() {
            if !values[column].is_finite() {
                column += 1;
                continue;
            }
            let band = bands.band_of(values[column]);
            let first = column;
            while column < values.len() && values[column].is_finite() && bands.band_of(values[column]) == band {
                column += 1;
            }
            let (x_first, y) = grid.centre(row * grid.columns + first);
            let x_last = x_first + (column - first - 1) as f64 * grid.spacing;
            let corners = [(x_first - half, y - half), (x_last + half, y + half)];
            runs.push(Rectangle::new(corners, bands.colour(band).filled()));
        }
    }
    drawing(chart.draw_series(runs), "the potential")?;
    Ok(())
}

/// The colour scale: each band's colour beside its range of potential, one band a step (the
/// edges are finer near the bottom), each edge labelled with its value.
fn draw_scale<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, bands: &ContourBands) -> Result<()> {
    let count = bands.count();
    let mut scale = drawing(
        ChartBuilder::on(area)
            .caption("potential (top band: and above)", ("sans-serif", 14))
            .margin(14)
            .y_label_area_size(54)
            .build_cartesian_2d(0.0..1.0, 0.0..count as f64),
        "the colour scale",
    )?;
    let edge_value = |step: &f64| format!("{:.2}", bands.lower_edge(step.round().max(0.0) as usize));
    drawing(
        scale
            .configure_mesh()
            .disable_x_mesh()
            .disable_y_mesh()
            .x_labels(0)
            .y_labels(count + 1)
            .y_label_formatter(&edge_value)
            .label_style(("sans-serif", 13))
            .draw(),
        "the colour scale's axis",
    )?;
    let cells = (0..count)
        .map(|band| Rectangle::new([(0.0, band as f64), (1.0, band as f64 + 1.0)], bands.colour(band).filled()));
    drawing(scale.draw_series(cells), "the colour scale")?;
    Ok(())
}

/// The marks drawn on the field and in the key.
#[derive(Debug, Clone, Copy)]
enum Mark {
    Ball,
    Attacker,
    Teammate,
    Start,
    End,
}

impl Mark {
    /// What the key calls it.
    fn label(self) -> &'static str {
        match self {
            Mark::Ball => "ball",
            Mark::Attacker => "primary attacker",
            Mark::Teammate => "teammate",
            Mark::Start => "descent's start",
            Mark::End => "local minimum reached",
        }
    }

    /// Draws the mark on `area` at `at` (chart or pixel coordinates).
    fn draw<DB: DrawingBackend, Coordinates: CoordTranslate>(
        self,
        area: &DrawingArea<DB, Coordinates>,
        at: Coordinates::From,
    ) -> Result<()>
    where
        Coordinates::From: Clone,
    {
        let (corner, centre) = ((MARK, MARK), (0, 0));
        let square = |colour: RGBColor| {
            EmptyElement::at(at.clone())
                + Rectangle::new([(-corner.0, -corner.1), corner], colour.filled())
                + Rectangle::new([(-corner.0, -corner.1), corner], BLACK.stroke_width(2))
        };
        let drawn = match self {
            Mark::Ball => area.draw(
                &(EmptyElement::at(at.clone())
                    + Circle::new(centre, MARK, BALL.filled())
                    + Circle::new(centre, MARK, BLACK.stroke_width(2))),
            ),
            Mark::Attacker => area.draw(&square(ATTACKER)),
            Mark::Teammate => area.draw(&square(TEAMMATE)),
            Mark::Start => area.draw(
                &(EmptyElement::at(at.clone())
                    + Circle::new(centre, MARK, BLACK.stroke_width(4))
                    + Circle::new(centre, MARK, WHITE.stroke_width(2))),
            ),
            Mark::End => {
                let arm = MARK + 2;
                let (down, up) = (vec![(-arm, -arm), (arm, arm)], vec![(-arm, arm), (arm, -arm)]);
                area.draw(
                    &(EmptyElement::at(at.clone())
                        + PathElement::new(down.clone(), BLACK.stroke_width(5))
                        + PathElement::new(up.clone(), BLACK.stroke_width(5))
                        + PathElement::new(down, WHITE.stroke_width(3))
                        + PathElement::new(up, WHITE.stroke_width(3))),
                )
            }
        };
        drawing(drawn, self.label())
    }
}
