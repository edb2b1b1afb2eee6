//! The picture of one localization run: the field, the start, the true path broken at each
//! kidnap (where it was picked up and put down, with the time), each filter's estimated path
//! (broken where it jumps) and its covariance ellipses every few seconds once it is fairly sure.

use anyhow::Result;
use cmpack_field::Field;
use cmpack_sim::localization_eval::RunRecord;
use plotters::prelude::*;

use crate::field_chart::{FieldView, draw_field, draw_legend, draw_paths, ellipse, field_chart};
use crate::figure::{drawing, png_figure};

/// Ellipses are drawn this often, seconds.
const ELLIPSE_INTERVAL: f64 = 2.0;
/// Ellipses of beliefs less sure than this (metres, the major deviation) are left out: while a
/// filter is still searching they would cover the field.
const ELLIPSE_MAX_DEVIATION: f64 = 0.3;
/// An estimate that moves farther than this between two frames jumped (a filter taking a new
/// pose): its path is broken there rather than drawn as motion, metres.
const PATH_JUMP: f64 = 0.25;
/// The colours of the filters' paths, in order.
const FILTER_COLOURS: [RGBColor; 2] = [RGBColor(30, 80, 200), RGBColor(210, 100, 0)];

/// `points` split into pieces at the given times (kidnaps) and wherever consecutive points are
/// farther apart than `jump`, so that a jump is not drawn as motion.
fn split_at(points: &[(f64, (f64, f64))], breaks: &[f64], jump: f64) -> Vec<Vec<(f64, f64)>> {
    let mut pieces: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    let mut next = breaks.iter().peekable();
    for &(time, point) in points {
        let kidnapped = next.next_if(|&&kidnap| time >= kidnap).is_some();
        let jumped = pieces
            .last()
            .and_then(|piece| piece.last())
            .is_some_and(|last| (last.0 - point.0).hypot(last.1 - point.1) > jump);
        if kidnapped || jumped {
            pieces.push(Vec::new());
        }
        if let Some(piece) = pieces.last_mut() {
            piece.push(point);
        }
    }
    pieces
}

/// The name a filter is shown under.
fn display_name(filter: &str) -> &str {
    match filter {
        "pcbl" => "PCBL",
        "particles" => "particle filter",
        other => other,
    }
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
        let true_path = split_at(&truth, &record.kidnaps, f64::INFINITY);
        draw_paths(&mut chart, &view, &true_path, BLACK.stroke_width(2), Some("true path"))?;
        for (filter, colour) in record.filters.iter().zip(FILTER_COLOURS) {
            let path: Vec<(f64, (f64, f64))> = filter
                .estimates
                .iter()
                .map(|sample| (sample.time, (sample.estimate.position.mean.x, sample.estimate.position.mean.y)))
                .collect();
            let name = display_name(&filter.name);
            let label = format!("{name}: estimated path");
            draw_paths(&mut chart, &view, &split_at(&path, &[], PATH_JUMP), colour.stroke_width(1), Some(&label))?;
            let mut next_ellipse = 0.0;
            let mut ellipses = Vec::new();
            for sample in &filter.estimates {
                let sure = sample.estimate.position.ellipse_axes().major_deviation <= ELLIPSE_MAX_DEVIATION;
                if sample.time >= next_ellipse && sure {
                    ellipses.push(ellipse(&sample.estimate.position, 2.0));
                    next_ellipse = sample.time + ELLIPSE_INTERVAL;
                }
            }
            let label = format!("{name}: two standard deviations, every {ELLIPSE_INTERVAL} s");
            draw_paths(&mut chart, &view, &ellipses, colour.mix(0.6).stroke_width(1), Some(&label))?;
        }
        let green = RGBColor(0, 150, 0);
        if let Some((_, start)) = record.truth.first() {
            drawing(
                chart.draw_series([Circle::new((start.x(), start.y()), 7, green.filled())]).map(|series| {
                    series.label("start").legend(move |(x, y)| Circle::new((x + 9, y), 5, green.filled()))
                }),
                "the start",
            )?;
        }
        let red = RGBColor(200, 0, 0);
        for (index, &kidnap) in record.kidnaps.iter().enumerate() {
            let Some(after) = record.truth.iter().position(|(time, _)| *time >= kidnap) else { continue };
            let (picked_up, put_down) = (record.truth[after.saturating_sub(1)].1, record.truth[after].1);
            let label = format!("{kidnap:.0} s");
            let series = drawing(
                chart.draw_series([EmptyElement::at((put_down.x(), put_down.y()))
                    + Cross::new((0, 0), 8, red.stroke_width(3))
                    + Text::new(label.clone(), (10, -18), ("sans-serif", 15))]),
                "a kidnap",
            )?;
            if index == 0 {
                series
                    .label("put down after a kidnap, at the time shown")
                    .legend(move |(x, y)| Cross::new((x + 9, y), 6, red.stroke_width(2)));
            }
            let series = drawing(
                chart.draw_series([EmptyElement::at((picked_up.x(), picked_up.y()))
                    + Circle::new((0, 0), 7, red.stroke_width(2))
                    + Text::new(label, (10, 6), ("sans-serif", 15))]),
                "a pick-up",
            )?;
            if index == 0 {
                series.label("picked up").legend(move |(x, y)| Circle::new((x + 9, y), 5, red.stroke_width(2)));
            }
        }
        draw_legend(&mut chart)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_break_at_each_kidnap_and_each_jump() {
        let points: Vec<(f64, (f64, f64))> = (0..6).map(|index| (f64::from(index), (f64::from(index), 0.0))).collect();
        let pieces = split_at(&points, &[2.0, 4.5], f64::INFINITY);
        assert_eq!(pieces.len(), 3);
        assert_eq!(pieces[0], [(0.0, 0.0), (1.0, 0.0)]);
        assert_eq!(pieces[2], [(5.0, 0.0)]);
        let jumpy = [(0.0, (0.0, 0.0)), (1.0, (0.1, 0.0)), (2.0, (2.0, 0.0)), (3.0, (2.1, 0.0))];
        assert_eq!(split_at(&jumpy, &[], 0.5).len(), 2);
    }
}
