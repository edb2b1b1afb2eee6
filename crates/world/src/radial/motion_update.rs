//! The motion update: every stored point is moved by the inverse of the robot's motion and re-binned
//! by its new angle (the nearest reading of a kind wins a bin); where two readings of one kind that
//! were in adjacent bins are no longer adjacent, the bins between are filled from the straight line
//! between them, so that walls stay continuous.

use cmpack_geometry::frames::Robot;
use cmpack_geometry::{Isometry2, Point2, Vector2};
use cmpack_vision::sonar::SonarObjectKind;
use nalgebra::Matrix2;

use crate::{RadialEntry, RadialModel};

/// A motion with a coordinate that is not a finite number.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the motion {0:?} is not finite")]
pub struct NonFiniteMotion(pub Isometry2<Robot, Robot>);

impl RadialModel {
    /// Moves the model by the robot's motion: `new_robot_in_old` is the robot frame after the motion,
    /// as a pose in the robot frame before it (odometry). A motion that is not finite is refused and
    /// leaves the model as it was.
    pub fn motion_update(&mut self, new_robot_in_old: &Isometry2<Robot, Robot>) -> Result<(), NonFiniteMotion> {
        if !new_robot_in_old.is_finite() {
            return Err(NonFiniteMotion(*new_robot_in_old));
        }
        if self.is_empty() {
            return Ok(());
        }
        let old_to_new = new_robot_in_old.inverse();
        let bin_count = self.bin_count;
        let max_fill_gap = self.parameters.max_fill_gap;
        let mut scratch = std::mem::take(&mut self.motion_scratch);
        for kind in SonarObjectKind::ALL {
            scratch.moved.clear();
            scratch.moved.extend(self.kind_entries(kind).iter().map(|slot| {
                slot.map(|entry| {
                    let moved = RadialEntry::at(old_to_new * entry.point_in_robot, entry.seen_at);
                    (self.bin_of(moved.point_in_robot.y.atan2(moved.point_in_robot.x)), moved)
                })
            }));
            scratch.rebinned.clear();
            scratch.rebinned.resize(bin_count, None);
            for &(bin, entry) in scratch.moved.iter().flatten() {
                keep_nearer(&mut scratch.rebinned[bin], entry);
            }
            // Each old bin with the next, the last with the first.
            let next_bins = scratch.moved.iter().skip(1).chain(scratch.moved.first());
            for (this, next) in scratch.moved.iter().zip(next_bins) {
                let (Some((first_bin, first)), Some((second_bin, second))) = (this, next) else {
                    continue;
                };
                if (second.point_in_robot - first.point_in_robot).norm() > max_fill_gap {
                    continue;
                }
                self.fill_between(&mut scratch.rebinned, (*first_bin, first), (*second_bin, second));
            }
            self.replace_kind_entries(kind, &scratch.rebinned);
        }
        self.motion_scratch = scratch;
        Ok(())
    }

    /// Fills the bins strictly between `first` and `second` (the shorter way round) where each bin's
    /// centre ray crosses the segment between their points; a fill is seen when the older of the two was.
    fn fill_between(
        &self,
        bins: &mut [Option<RadialEntry>],
        (first_bin, first): (usize, &RadialEntry),
        (second_bin, second): (usize, &RadialEntry),
    ) {
        let count = self.bin_count as i64;
        let mut steps = (second_bin as i64 - first_bin as i64).rem_euclid(count);
        if steps > count / 2 {
            steps -= count;
        }
        if steps.abs() <= 1 || steps.abs() >= count / 2 {
            return;
        }
        let seen_at = first.seen_at.min(second.seen_at);
        for step in 1..steps.abs() {
            let bin = (first_bin as i64 + step * steps.signum()).rem_euclid(count) as usize;
            let angle = self.bin_angle(bin);
            if let Some(point) = ray_meets_segment(angle, first.point_in_robot, second.point_in_robot) {
                keep_nearer(&mut bins[bin], RadialEntry::at(point, seen_at));
            }
        }
    }
}

/// Where the ray from the origin at `angle` crosses the segment from `start` to `end`, if it does.
fn ray_meets_segment(angle: f64, start: Point2<Robot>, end: Point2<Robot>) -> Option<Point2<Robot>> {
    let direction = Vector2::<Robot>::new(angle.cos(), angle.sin());
    let along = end - start;
    // s * direction = start + t * along, for s > 0 and t in [0, 1].
    let solved = Matrix2::from_columns(&[direction.inner, -along.inner]).try_inverse()? * start.inner.coords;
    let (distance, fraction) = (solved.x, solved.y);
    (distance > 0.0 && (-1e-9..=1.0 + 1e-9).contains(&fraction))
        .then(|| Point2::new(direction.x * distance, direction.y * distance))
}

fn keep_nearer(slot: &mut Option<RadialEntry>, candidate: RadialEntry) {
    if slot.is_none_or(|held| candidate.distance < held.distance) {
        *slot = Some(candidate);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RadialParameters;
    use SonarObjectKind::{Robot, Wall};
    use proptest::prelude::*;

    fn model() -> RadialModel {
        RadialModel::new(RadialParameters::default()).unwrap()
    }

    fn put(
        model: &mut RadialModel,
        kind: SonarObjectKind,
        point: Point2<cmpack_geometry::frames::Robot>,
        seen_at: f64,
    ) {
        let bin = model.bin_of(point.y.atan2(point.x));
        model.set(kind, bin, Some(RadialEntry::at(point, seen_at)));
    }

    #[test]
    fn turning_left_moves_readings_right_and_walking_forward_brings_them_nearer() {
        let mut turned = model();
        put(&mut turned, Robot, Point2::new(1.0, 0.0), 0.0);
        turned.motion_update(&Isometry2::new(0.0, 0.0, 10f64.to_radians())).unwrap();
        let bin = turned.bin_of(-10f64.to_radians());
        assert_eq!(turned.entries_of(Robot).map(|(bin, _)| bin).collect::<Vec<_>>(), [bin]);
        assert!((turned.entry(Robot, bin).unwrap().distance - 1.0).abs() < 1e-12);

        let mut walked = model();
        put(&mut walked, Robot, Point2::new(1.0, 0.0), 0.0);
        walked.motion_update(&Isometry2::new(0.4, 0.0, 0.0)).unwrap();
        assert!(walked.motion_update(&Isometry2::new(f64::NAN, 0.0, 0.0)).is_err());
        assert!((walked.entry(Robot, 0).unwrap().distance - 0.6).abs() < 1e-12);
        let entry = walked.entry(Robot, 0).unwrap();
        assert!((entry.distance - 0.6).abs() < 1e-12 && (entry.point_in_robot.x - 0.6).abs() < 1e-12);
    }

    #[test]
    fn walking_towards_a_wall_keeps_it_continuous_on_its_straight_line() {
        let mut model = model();
        // A wall along x = 1 m seen from -30 deg to +30 deg, one reading per bin.
        for step in -6i32..=6 {
            let angle = f64::from(step) * model.parameters().bin_spacing;
            put(&mut model, Wall, Point2::new(1.0, angle.tan()), 2.0 + f64::from(step.abs()));
        }
        model.motion_update(&Isometry2::new(0.6, 0.0, 0.0)).unwrap();
        let bins: Vec<usize> = model.entries_of(Wall).map(|(bin, _)| bin).collect();
        // From 0.4 m the wall's ends at y = +-0.577 m are 55 deg away: 11 bins each side, none missing.
        let expected: Vec<usize> = (0..=11).chain(61..72).collect();
        assert_eq!(bins, expected);
        for (bin, entry) in model.entries_of(Wall) {
            assert!((entry.point_in_robot.x - 0.4).abs() < 1e-9, "bin {bin}: {:?}", entry.point_in_robot);
            let angle = entry.point_in_robot.y.atan2(entry.point_in_robot.x);
            assert!((angle - model.bin_angle(bin)).abs() < model.parameters().bin_spacing / 2.0 + 1e-9);
        }
        // A filled bin is as old as the older of the two readings it joins.
        let filled = model.entry(Wall, 11).unwrap();
        assert!(filled.seen_at >= 2.0 && filled.seen_at <= 8.0);
    }

    #[test]
    fn a_wall_passing_by_in_small_steps_stays_continuous() {
        let mut model = model();
        // A wall along y = -0.6 m seen from -60 deg to -90 deg, one reading per bin.
        for step in 12i32..=18 {
            let angle = -f64::from(step) * model.parameters().bin_spacing;
            put(&mut model, Wall, Point2::new(-0.6 / angle.tan(), -0.6), 0.0);
        }
        for frame in 0..100 {
            model.motion_update(&Isometry2::new(0.006, 0.0, 0.0)).unwrap();
            let mut bins: Vec<usize> = model.entries_of(Wall).map(|(bin, _)| bin).collect();
            bins.sort_unstable();
            assert!(bins.windows(2).all(|pair| pair[1] == pair[0] + 1), "frame {frame}: {bins:?}");
        }
    }

    #[test]
    fn readings_that_were_far_apart_are_not_joined() {
        let sidestep = |max_fill_gap: f64| {
            let mut model = RadialModel::new(RadialParameters { max_fill_gap, ..RadialParameters::default() }).unwrap();
            let spacing = model.parameters().bin_spacing;
            // Adjacent bins, 1.4 m apart: a near thing at 0.6 m and a far one at 2 m.
            put(&mut model, Wall, Point2::new(0.6, 0.0), 0.0);
            put(&mut model, Wall, Point2::new(2.0 * spacing.cos(), 2.0 * spacing.sin()), 0.0);
            // A step of 0.5 m to the left puts them at -40 and -9 deg.
            model.motion_update(&Isometry2::new(0.0, 0.5, 0.0)).unwrap();
            model.entries_of(Wall).map(|(bin, _)| bin).collect::<Vec<_>>()
        };
        assert_eq!(sidestep(0.5), [64, 70]);
        assert_eq!(sidestep(2.0), (64..=70).collect::<Vec<_>>());
    }

    proptest! {
        #[test]
        fn after_any_motion_every_entry_sits_in_the_bin_of_its_own_angle(
            points in prop::collection::vec((-3.0f64..3.0, -3.0f64..3.0), 1..40),
            x in -0.3f64..0.3, y in -0.3f64..0.3, theta in -0.5f64..0.5,
        ) {
            let mut model = model();
            for (px, py) in points {
                put(&mut model, Wall, Point2::new(px, py), 1.0);
            }
            model.motion_update(&Isometry2::new(x, y, theta)).unwrap();
            prop_assert_eq!(model.len(), model.entries_of(Wall).count());
            for (bin, entry) in model.entries_of(Wall) {
                let point = entry.point_in_robot;
                prop_assert_eq!(model.bin_of(point.y.atan2(point.x)), bin);
                prop_assert!((entry.distance - point.coords.norm()).abs() < 1e-12);
                prop_assert_eq!(entry.seen_at, 1.0);
            }
        }
    }
}
