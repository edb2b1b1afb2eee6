//! The map itself: per object kind and angle bin around the robot, the distance, the time last seen
//! and the point in the robot frame (origin on the ground under the neck, +x forward, +y left).

use cmpack_geometry::frames::Robot;
use cmpack_geometry::{Point2, normalize_angle};
use cmpack_vision::sonar::SonarObjectKind;

use crate::{RadialParameterError, RadialParameters};

/// One remembered reading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadialEntry {
    /// Ground distance from the base of the neck, metres.
    pub distance: f64,
    /// Simulation time when it was last seen, seconds.
    pub seen_at: f64,
    /// The point in the robot frame, metres.
    pub point_in_robot: Point2<Robot>,
}

impl RadialEntry {
    /// An entry at `point_in_robot`, seen at `seen_at`.
    pub fn at(point_in_robot: Point2<Robot>, seen_at: f64) -> Self {
        Self { distance: point_in_robot.coords.norm(), seen_at, point_in_robot }
    }
}

/// The radial model: for each [`SonarObjectKind`] and each angle bin, the nearest reading, if any.
#[derive(Debug, Clone)]
pub struct RadialModel {
    pub(crate) parameters: RadialParameters,
    pub(crate) bin_count: usize,
    /// Kind-major: the entry of `kind` in `bin` is at `kind.index() * bin_count + bin`.
    entries: Vec<Option<RadialEntry>>,
    /// How many of the entries are there, so that an empty model is known to be so at once.
    held: usize,
    /// The motion update's working lists, kept so that an update allocates nothing (not part of
    /// what the model holds).
    pub(crate) motion_scratch: MotionScratch,
}

/// The motion update's working lists for one kind: each old bin's entry moved, with its new bin,
/// and the new bins.
#[derive(Debug, Clone, Default)]
pub(crate) struct MotionScratch {
    pub moved: Vec<Option<(usize, RadialEntry)>>,
    pub rebinned: Vec<Option<RadialEntry>>,
}

/// Two models are equal when they hold the same entries under the same parameters.
impl PartialEq for RadialModel {
    fn eq(&self, other: &Self) -> bool {
        (&self.parameters, self.bin_count, &self.entries, self.held)
            == (&other.parameters, other.bin_count, &other.entries, other.held)
    }
}

impl RadialModel {
    /// An empty model with checked parameters.
    pub fn new(parameters: RadialParameters) -> Result<Self, RadialParameterError> {
        let bin_count = parameters.validate()?;
        let entries = vec![None; bin_count * SonarObjectKind::ALL.len()];
        Ok(Self { parameters, bin_count, entries, held: 0, motion_scratch: MotionScratch::default() })
    }

    /// The parameters in use.
    pub fn parameters(&self) -> &RadialParameters {
        &self.parameters
    }

    /// Number of angle bins in a full turn.
    pub fn bin_count(&self) -> usize {
        self.bin_count
    }

    /// The centre angle of `bin` in the robot frame, radians in (-pi, pi]: `bin * bin_spacing`, normalised.
    pub fn bin_angle(&self, bin: usize) -> f64 {
        normalize_angle(bin as f64 * self.parameters.bin_spacing)
    }

    /// The bin whose centre is nearest `angle_in_robot`.
    pub fn bin_of(&self, angle_in_robot: f64) -> usize {
        let steps = (angle_in_robot / self.parameters.bin_spacing).round() as i64;
        steps.rem_euclid(self.bin_count as i64) as usize
    }

    /// The entry of `kind` in `bin`, if there is one.
    pub fn entry(&self, kind: SonarObjectKind, bin: usize) -> Option<&RadialEntry> {
        self.kind_entries(kind).get(bin)?.as_ref()
    }

    /// Every entry of `kind`, with its bin, in bin order.
    pub fn entries_of(&self, kind: SonarObjectKind) -> impl Iterator<Item = (usize, &RadialEntry)> + '_ {
        self.kind_entries(kind).iter().enumerate().filter_map(|(bin, entry)| entry.as_ref().map(|entry| (bin, entry)))
    }

    /// Sets the entry of `kind` in `bin` (`None` erases it).
    pub fn set(&mut self, kind: SonarObjectKind, bin: usize, entry: Option<RadialEntry>) {
        let index = kind.index() * self.bin_count + bin % self.bin_count;
        self.held = self.held + usize::from(entry.is_some()) - usize::from(self.entries[index].is_some());
        self.entries[index] = entry;
    }

    /// How many entries it holds, of every kind.
    pub fn len(&self) -> usize {
        self.held
    }

    /// True when it holds no entry.
    pub fn is_empty(&self) -> bool {
        self.held == 0
    }

    /// Forgets every entry last seen more than `max_age` before `now`.
    pub fn age_out(&mut self, now: f64) {
        let max_age = self.parameters.max_age;
        for slot in &mut self.entries {
            if slot.is_some_and(|entry| now - entry.seen_at > max_age) {
                *slot = None;
                self.held -= 1;
            }
        }
    }

    pub(crate) fn kind_entries(&self, kind: SonarObjectKind) -> &[Option<RadialEntry>] {
        let start = kind.index() * self.bin_count;
        &self.entries[start..start + self.bin_count]
    }

    /// Puts `entries` (one per bin) in place of those of `kind`.
    pub(crate) fn replace_kind_entries(&mut self, kind: SonarObjectKind, entries: &[Option<RadialEntry>]) {
        let start = kind.index() * self.bin_count;
        let slots = &mut self.entries[start..start + self.bin_count];
        let count = |slots: &[Option<RadialEntry>]| slots.iter().filter(|slot| slot.is_some()).count();
        self.held = self.held + count(entries) - count(slots);
        slots.copy_from_slice(entries);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_follow_the_sonar_angles_and_old_entries_age_out() {
        let mut model = RadialModel::new(RadialParameters::default()).unwrap();
        assert_eq!(model.bin_count(), 72);
        assert_eq!(model.bin_of(0.0), 0);
        assert_eq!(model.bin_of(-5f64.to_radians()), 71);
        assert_eq!(model.bin_of(std::f64::consts::PI), 36);
        assert!((model.bin_angle(71) + 5f64.to_radians()).abs() < 1e-12);
        assert!((model.bin_angle(36) - std::f64::consts::PI).abs() < 1e-12);
        model.set(SonarObjectKind::Ball, 3, Some(RadialEntry::at(Point2::new(0.3, 0.4), 1.0)));
        model.set(SonarObjectKind::Wall, 3, Some(RadialEntry::at(Point2::new(1.0, 0.2), 4.0)));
        assert_eq!(model.entry(SonarObjectKind::Ball, 3).unwrap().distance, 0.5);
        model.set(SonarObjectKind::Wall, 3, Some(RadialEntry::at(Point2::new(1.0, 0.3), 4.0)));
        assert_eq!(model.len(), 2, "a bin's entry replaced is counted once");
        model.age_out(5.0);
        assert!(model.entry(SonarObjectKind::Ball, 3).is_some());
        model.age_out(5.5);
        assert!(model.entry(SonarObjectKind::Ball, 3).is_none());
        assert_eq!(model.len(), 1);
        assert_eq!(model.entries_of(SonarObjectKind::Wall).map(|(bin, _)| bin).collect::<Vec<_>>(), [3]);
        // A bin past the last is no bin (not the next kind's first).
        model.set(SonarObjectKind::Stripe, 0, Some(RadialEntry::at(Point2::new(0.3, 0.0), 5.0)));
        assert!(model.entry(SonarObjectKind::Wall, 72).is_none());
    }
}
