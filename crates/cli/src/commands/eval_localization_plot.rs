//! The picture of one localization run: the field, the true path broken at each kidnap, each
//! filter's estimated path, and its covariance ellipses every few seconds.

use anyhow::Result;
use cmpack_field::Field;
use cmpack_sim::localization_eval::RunRecord;
use plotters::prelude::*;

use crate::field_chart::{FieldView, draw_field, draw_legend, draw_paths, ellipse, field_chart};
use crate::figure::{drawing, png_figure};

/// Ellipses are drawn this often, seconds.
const ELLIPSE_INTERVAL: f64 = 2.0;
/// The colours of the filters' paths, in order.
const FILTER_COLOURS: [RGBColor; 2] = [RGBColor(30, 80, 200), RGBColor(210, 100, 0)];

/// `points` split into pieces at the given times (kidnaps), so the path does not jump.
fn split_at(points: &[(f64, (f64, f64))], breaks: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut pieces = vec![Vec::new()];
    let mut next = breaks.iter().peekable();
    for &(time, point) in points {
        if next.next_if(|&&kidnap| time >= kidnap).is_some() {
            pieces.push(Vec::new());
        }
        if let Some(piece) = pieces.last_mut() {
            piece.push(point);
        }
    }
    pieces
}

/// Draws the run as a PNG.
pub fn draw_run(record: &RunRecord, field: &Field) -> Result<Vec<u8>> {
    let margin = 0.15;
    let view = FieldView {
        x: -field.half_length() - field.goals.depth - margin..field.half_length() + field.goals.depth + margin,
        y: -field.half_width() - margin..field.half_width() + margin,
    };
    let title = format!(
        "Localization, seed {}: {} s walking, {} perception, kidnapped at {}",
        record.setup.seed,
        record.setup.seconds,
        match record.setup.perception {
            cmpack_sim::localization_eval::PerceptionKind::Rendered => "rendered",
            cmpack_sim::localization_eval::PerceptionKind::Modelled => "modelled",
        },
        if record.kidnaps.is_empty() {
            "no time".to_owned()
        } else {
            record.kidnaps.iter().map(|time| format!("{time:.0} s")).collect::<Vec<_>>().join(", ")
        }
    );
    let width = 1400;
    let height = (f64::from(width) * (view.y.end - view.y.start) / (view.x.end - view.x.start)) as u32 + 60;
    png_figure(width, height, |root| {
        let mut chart = field_chart(root, &title, &view)?;
        draw_field(&mut chart, field)?;
        let truth: Vec<(f64, (f64, f64))> =
            record.truth.iter().map(|(time, pose)| (*time, (pose.x(), pose.y()))).collect();
        draw_paths(&mut chart, &view, &split_at(&truth, &record.kidnaps), BLACK.stroke_width(2), Some("true path"))?;
        for (filter, colour) in record.filters.iter().zip(FILTER_COLOURS) {
            let path: Vec<(f64, (f64, f64))> = filter
                .estimates
                .iter()
                .map(|sample| (sample.time, (sample.estimate.position.mean.x, sample.estimate.position.mean.y)))
                .collect();
            let label = format!("{} estimate", filter.name);
            draw_paths(&mut chart, &view, &split_at(&path, &record.kidnaps), colour.stroke_width(1), Some(&label))?;
            let mut next_ellipse = 0.0;
            let mut ellipses = Vec::new();
            for sample in &filter.estimates {
                if sample.time >= next_ellipse {
                    ellipses.push(ellipse(&sample.estimate.position, 2.0));
                    next_ellipse = sample.time + ELLIPSE_INTERVAL;
                }
            }
            let label = format!("{}: 2-deviation ellipse every {ELLIPSE_INTERVAL} s", filter.name);
            draw_paths(&mut chart, &view, &ellipses, colour.mix(0.6).stroke_width(1), Some(&label))?;
        }
        let kidnapped_at: Vec<(f64, f64)> = record
            .kidnaps
            .iter()
            .filter_map(|&kidnap| record.truth.iter().find(|(time, _)| *time >= kidnap))
            .map(|(_, pose)| (pose.x(), pose.y()))
            .collect();
        let red = RGBColor(200, 0, 0);
        drawing(
            chart.draw_series(kidnapped_at.into_iter().map(|point| Cross::new(point, 8, red.stroke_width(3)))).map(
                |series| {
                    series
                        .label("put down after a kidnap")
                        .legend(move |(x, y)| Cross::new((x + 9, y), 6, red.stroke_width(2)))
                },
            ),
            "the kidnaps",
        )?;
        draw_legend(&mut chart)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_break_at_each_kidnap() {
        let points: Vec<(f64, (f64, f64))> = (0..6).map(|index| (f64::from(index), (f64::from(index), 0.0))).collect();
        let pieces = split_at(&points, &[2.0, 4.5]);
        assert_eq!(pieces.len(), 3);
        assert_eq!(pieces[0], [(0.0, 0.0), (1.0, 0.0)]);
        assert_eq!(pieces[2], [(5.0, 0.0)]);
    }
}
