//! Opponents (the CMPack'02 report, section 3.2): each robot of the other team seen is matched to
//! the nearest tracked opponent; within the match distance the two are merged, else the sighting
//! replaces the opponent seen longest ago.

use cmpack_geometry::Gaussian2;
use cmpack_geometry::frames::Field;

use crate::WorldParameters;

/// One opponent tracked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackedOpponent {
    /// Where, field frame.
    pub position: Gaussian2<Field>,
    /// When it was last seen, seconds.
    pub last_seen: f64,
}

/// The opponents tracked, at most the other team's size.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Opponents {
    tracked: Vec<TrackedOpponent>,
}

impl Opponents {
    /// The opponents tracked so far.
    pub fn tracked(&self) -> &[TrackedOpponent] {
        &self.tracked
    }

    /// Takes in an opponent seen at `now`, placed on the field as `sighting`.
    pub fn seen(&mut self, now: f64, sighting: Gaussian2<Field>, parameters: &WorldParameters) {
        if !sighting.is_finite() {
            return;
        }
        let nearest = self
            .tracked
            .iter()
            .enumerate()
            .map(|(index, opponent)| (opponent.position.mean.distance(&sighting.mean), index))
            .min_by(|(a, _), (b, _)| a.total_cmp(b));
        match nearest {
            Some((distance, index)) if distance < parameters.opponent_match_distance => {
                let opponent = &mut self.tracked[index];
                opponent.position = opponent.position.fuse(&sighting).unwrap_or(sighting);
                opponent.last_seen = now;
            }
            _ if self.tracked.len() < parameters.opponent_count => {
                self.tracked.push(TrackedOpponent { position: sighting, last_seen: now });
            }
            _ => {
                if let Some(oldest) = self.tracked.iter_mut().min_by(|a, b| a.last_seen.total_cmp(&b.last_seen)) {
                    *oldest = TrackedOpponent { position: sighting, last_seen: now };
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::Point2;

    fn at(x: f64, y: f64) -> Gaussian2<Field> {
        Gaussian2::isotropic(Point2::new(x, y), 0.1)
    }

    #[test]
    fn a_sighting_within_half_a_metre_merges_and_one_farther_away_is_a_new_robot() {
        let parameters = WorldParameters::default();
        assert_eq!(parameters.opponent_match_distance, 0.5);
        let mut opponents = Opponents::default();
        opponents.seen(0.0, at(1.0, 0.0), &parameters);
        opponents.seen(0.1, at(1.4, 0.0), &parameters);
        assert_eq!(opponents.tracked().len(), 1);
        let merged = opponents.tracked()[0];
        assert!((merged.position.mean.x - 1.2).abs() < 1e-9 && merged.last_seen == 0.1, "{merged:?}");
        opponents.seen(0.2, at(1.8, 0.0), &parameters);
        assert_eq!(opponents.tracked().len(), 2, "0.6 m from the merged one");
    }

    #[test]
    fn with_every_slot_taken_a_new_robot_replaces_the_one_seen_longest_ago() {
        let parameters = WorldParameters::default();
        let mut opponents = Opponents::default();
        for (index, time) in [3.0, 1.0, 4.0, 2.0].into_iter().enumerate() {
            opponents.seen(time, at(index as f64 * 1.0 - 1.5, 1.0), &parameters);
        }
        assert_eq!(opponents.tracked().len(), 4);
        opponents.seen(5.0, at(0.0, -1.0), &parameters);
        assert_eq!(opponents.tracked().len(), 4);
        assert_eq!(opponents.tracked()[1].position.mean, Point2::new(0.0, -1.0), "the one last seen at 1 s went");
        assert!(opponents.tracked().iter().all(|opponent| opponent.last_seen != 1.0));
    }
}
