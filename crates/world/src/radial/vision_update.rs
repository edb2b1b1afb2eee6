//! The vision update: along every scan line, erase whatever the line should have seen (between its
//! visible start and where it was blocked), then write what it did see.

use cmpack_geometry::Point2;
use cmpack_vision::sonar::{LineObjects, SonarLine, SonarObjectKind};

use crate::{RadialEntry, RadialModel};

impl RadialModel {
    /// Applies one frame's sonar lines, seen at simulation time `now` (seconds), then forgets old entries.
    pub fn vision_update(&mut self, lines: &[SonarLine], now: f64) {
        for line in lines {
            self.update_along(line.line.angle_in_robot, &line.objects, now);
        }
        self.age_out(now);
    }

    /// Applies what one line at `angle_in_robot` showed at time `now`: every entry of its bin between
    /// the visible start and where the line was blocked (its nearest occluding object, or its visible
    /// end), by more than the erase margin, is erased, and each object found is written.
    pub fn update_along(&mut self, angle_in_robot: f64, objects: &LineObjects, now: f64) {
        let bin = self.bin_of(angle_in_robot);
        let margin = self.parameters.erase_margin;
        let (seen_from, seen_until) = (objects.visible_start * (1.0 + margin), objects.seen_until() * (1.0 - margin));
        for kind in SonarObjectKind::ALL {
            let should_have_been_seen =
                self.entry(kind, bin).is_some_and(|entry| entry.distance >= seen_from && entry.distance < seen_until);
            if should_have_been_seen {
                self.set(kind, bin, None);
            }
        }
        let (sin, cos) = angle_in_robot.sin_cos();
        for object in &objects.objects {
            let point = Point2::new(object.distance * cos, object.distance * sin);
            self.set(object.kind, bin, Some(RadialEntry::at(point, now)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RadialParameters;
    use cmpack_vision::sonar::SonarObject;

    fn line(visible: (f64, f64), objects: &[(SonarObjectKind, f64)]) -> LineObjects {
        LineObjects {
            visible_start: visible.0,
            visible_end: visible.1,
            clear_start: None,
            clear_end: None,
            objects: objects
                .iter()
                .map(|&(kind, distance)| SonarObject { kind, distance, image_point: [0.0; 2] })
                .collect(),
        }
    }

    fn at(model: &RadialModel, bin: usize, distance: f64) -> Option<RadialEntry> {
        let angle = model.bin_angle(bin);
        Some(RadialEntry::at(Point2::new(distance * angle.cos(), distance * angle.sin()), 0.0))
    }

    fn distance(model: &RadialModel, kind: SonarObjectKind, bin: usize) -> Option<f64> {
        model.entry(kind, bin).map(|entry| entry.distance)
    }

    #[test]
    fn what_should_have_been_seen_is_erased_and_what_could_not_be_seen_is_kept() {
        use SonarObjectKind::{Ball, Robot, Wall};
        let mut model = RadialModel::new(RadialParameters::default()).unwrap();
        for bin in 0..3 {
            model.set(Wall, bin, at(&model, bin, 1.0));
        }
        model.set(Robot, 0, at(&model, 0, 0.5));
        model.set(Ball, 1, at(&model, 1, 0.4));
        model.set(Ball, 3, at(&model, 3, 0.7));
        let spacing = model.parameters().bin_spacing;
        // Bin 0 sees from 0.3 m to a wall at 1.2 m: the robot at 0.5 m and the wall at 1.0 m are gone.
        model.update_along(0.0, &line((0.3, 2.0), &[(Wall, 1.2)]), 1.0);
        // Bin 1 sees only from 1.1 m on: the wall at 1.0 m and the ball at 0.4 m were not in view.
        model.update_along(spacing, &line((1.1, 2.0), &[]), 1.0);
        // Bin 2 sees a robot at 0.6 m: the wall at 1.0 m is hidden behind it.
        model.update_along(2.0 * spacing, &line((0.2, 2.0), &[(Robot, 0.6)]), 1.0);
        assert!((distance(&model, Wall, 0).unwrap() - 1.2).abs() < 1e-12);
        assert_eq!(distance(&model, Robot, 0), None);
        assert_eq!(model.entry(Wall, 0).unwrap().seen_at, 1.0);
        assert!((distance(&model, Wall, 1).unwrap() - 1.0).abs() < 1e-12);
        assert!((distance(&model, Ball, 1).unwrap() - 0.4).abs() < 1e-12);
        assert!((distance(&model, Wall, 2).unwrap() - 1.0).abs() < 1e-12);
        assert!((distance(&model, Robot, 2).unwrap() - 0.6).abs() < 1e-12);
        // No line at bin 3: its ball stays.
        assert!((distance(&model, Ball, 3).unwrap() - 0.7).abs() < 1e-12);
        // A line that sees all of bin 1 and nothing in it clears it.
        model.update_along(spacing, &line((0.1, 3.0), &[]), 1.5);
        assert_eq!((distance(&model, Wall, 1), distance(&model, Ball, 1)), (None, None));
    }

    #[test]
    fn readings_at_the_edge_of_what_a_line_saw_are_kept() {
        use SonarObjectKind::{Robot, Wall};
        let mut model = RadialModel::new(RadialParameters::default()).unwrap();
        model.set(Robot, 0, at(&model, 0, 0.97));
        model.set(Robot, 1, at(&model, 1, 0.93));
        let spacing = model.parameters().bin_spacing;
        // Within 5% of the wall that blocks the line: kept; farther inside: erased.
        model.update_along(0.0, &line((0.2, 3.0), &[(Wall, 1.0)]), 1.0);
        model.update_along(spacing, &line((0.2, 3.0), &[(Wall, 1.0)]), 1.0);
        assert!(model.entry(Robot, 0).is_some());
        assert!(model.entry(Robot, 1).is_none());
    }

    #[test]
    fn entries_not_seen_again_age_out_at_the_vision_update() {
        let mut model = RadialModel::new(RadialParameters { max_age: 2.0, ..RadialParameters::default() }).unwrap();
        model.update_along(0.0, &line((0.2, 2.0), &[(SonarObjectKind::Ball, 0.5)]), 1.0);
        model.vision_update(&[], 2.9);
        assert!(model.entry(SonarObjectKind::Ball, 0).is_some());
        model.vision_update(&[], 3.1);
        assert!(model.entry(SonarObjectKind::Ball, 0).is_none());
    }
}
