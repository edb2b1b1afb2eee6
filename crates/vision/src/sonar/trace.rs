//! Tracing a scan line through the colour map: one sample per pixel step along the line's major
//! image axis, run-length encoded into stretches of one colour class, each with its start and end
//! in the image, its length in samples and the ground ranges where it begins and ends.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Image;

use crate::sonar::ScanLine;

/// A stretch of one colour class along a scan line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineRun {
    /// Colour class index (as in the colour map).
    pub class: u8,
    /// Image point where the run begins: the line's start, or halfway between the last sample of the
    /// run before and this run's first sample.
    pub start: Point2<Image>,
    /// Image point where the run ends, likewise.
    pub end: Point2<Image>,
    /// Number of samples (pixel steps along the line) in the run.
    pub samples: u32,
    /// Ground distance from the base of the neck where the run begins, metres.
    pub near_range: f64,
    /// Ground distance where it ends, metres.
    pub far_range: f64,
}

/// Traces `line` through a row-major colour map of `width` x `height` into `runs` (cleared first),
/// ordered from the near end of the line to the far end. A map smaller than `width * height` gives no runs.
pub fn trace_line(line: &ScanLine, color_map: &[u8], width: usize, height: usize, runs: &mut Vec<LineRun>) {
    runs.clear();
    if width == 0 || height == 0 || color_map.len() < width * height {
        return;
    }
    let delta = line.image_end - line.image_start;
    let steps = delta.x.abs().max(delta.y.abs()).ceil().max(1.0) as u32;
    let step = delta / f64::from(steps);
    let (last_x, last_y) = (width - 1, height - 1);
    let class_at = |point: Point2<Image>| {
        // `as usize` saturates at 0 for negative values; the border points of the line clamp in.
        let x = (point.x.floor().max(0.0) as usize).min(last_x);
        let y = (point.y.floor().max(0.0) as usize).min(last_y);
        color_map[y * width + x]
    };
    let mut current = LineRun {
        class: class_at(line.image_start),
        start: line.image_start,
        end: line.image_start,
        samples: 1,
        near_range: line.near_range,
        far_range: line.near_range,
    };
    for index in 1..=steps {
        let point = line.image_start + step * f64::from(index);
        let class = class_at(point);
        if class == current.class {
            current.samples += 1;
            continue;
        }
        let boundary = point - step / 2.0;
        let boundary_range = line.range_at(&boundary);
        current.end = boundary;
        current.far_range = boundary_range;
        runs.push(current);
        current =
            LineRun { class, start: boundary, end: boundary, samples: 1, near_range: boundary_range, far_range: 0.0 };
    }
    current.end = line.image_end;
    current.far_range = line.far_range;
    runs.push(current);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sonar::SonarParameters;
    use cmpack_aibo::{BodyPosture, CameraModel, HeadAngles, HeadGeometry};

    fn straight_ahead() -> ScanLine {
        let head = HeadGeometry::default();
        let camera = CameraModel::new(&head, &BodyPosture::default(), &HeadAngles::new(-0.3, 0.0, 0.0, &head).unwrap());
        ScanLine::new(&camera, 0, 0.0, &SonarParameters::default()).unwrap()
    }

    #[test]
    fn runs_cover_the_line_in_order_with_their_classes_and_lengths() {
        let line = straight_ahead();
        let (width, height) = (176, 144);
        // Rows 100 and below green (class 5), rows 90..100 white (6), above that background (0).
        let color_map: Vec<u8> = (0..width * height)
            .map(|index| match index / width {
                row if row >= 100 => 5,
                row if row >= 90 => 6,
                _ => 0,
            })
            .collect();
        let mut runs = Vec::new();
        trace_line(&line, &color_map, width, height, &mut runs);
        let classes: Vec<u8> = runs.iter().map(|run| run.class).collect();
        assert_eq!(classes, [5, 6, 0]);
        assert_eq!(runs[1].samples, 10);
        assert!((runs[1].start.y - 100.0).abs() < 0.51 && (runs[1].end.y - 90.0).abs() < 0.51, "{:?}", runs[1]);
        assert_eq!(runs[0].start, line.image_start);
        assert_eq!(runs[2].end, line.image_end);
        for pair in runs.windows(2) {
            assert_eq!(pair[0].end, pair[1].start);
            assert_eq!(pair[0].far_range, pair[1].near_range);
            assert!(pair[0].near_range < pair[0].far_range);
        }
        // The white run begins where row 100 meets the ground, as the camera sees it.
        let expected = line.range_at(&Point2::new(88.0, 100.0));
        assert!((runs[1].near_range - expected).abs() < 0.02 * expected, "{} vs {expected}", runs[1].near_range);
    }

    #[test]
    fn a_map_too_small_for_its_size_gives_no_runs() {
        let mut runs = vec![];
        trace_line(&straight_ahead(), &[0; 10], 176, 144, &mut runs);
        assert!(runs.is_empty());
    }
}
