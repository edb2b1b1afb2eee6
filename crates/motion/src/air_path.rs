//! A paw's path through the air, in the walk frame: in x and y a Hermite cubic to the set-down
//! target (arriving with the set-down velocity), in z a Hermite rise to the lift bound and a
//! Hermite fall to the target. Each frame the cubics are re-planned from the paw's current position
//! and velocity, so that when foot placement moves the target (the body's expected motion changed)
//! the paw bends its path smoothly instead of jumping; with a steady target the path is exactly the
//! cubic planned at lift-off.

use nalgebra::Vector3;

use crate::foot_placement::SetDownTarget;
use crate::hermite::HermiteSegment;

/// Slack when comparing times, seconds.
const TIME_SLACK: f64 = 1e-9;

/// The state of a paw in the air.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirPath {
    position: Vector3<f64>,
    velocity: Vector3<f64>,
    time: f64,
    apex_time: f64,
    set_down_time: f64,
    apex_height: f64,
    target: Option<SetDownTarget>,
}

impl AirPath {
    /// A paw leaving the ground at `position` with `velocity` (walk frame) at simulation time
    /// `time`, to be in the air for `duration` seconds with its path's top `apex_height` above the ground.
    pub fn lift_off(
        position: Vector3<f64>,
        velocity: Vector3<f64>,
        time: f64,
        duration: f64,
        apex_height: f64,
    ) -> Self {
        Self {
            position,
            velocity,
            time,
            apex_time: time + duration / 2.0,
            set_down_time: time + duration,
            apex_height,
            target: None,
        }
    }

    /// Simulation time of set-down, seconds.
    pub fn set_down_time(&self) -> f64 {
        self.set_down_time
    }

    /// True once the path has reached its set-down time.
    pub fn is_down(&self) -> bool {
        self.time >= self.set_down_time - TIME_SLACK
    }

    /// The paw now, walk frame, metres.
    pub fn position(&self) -> Vector3<f64> {
        self.position
    }

    /// Moves the paw on to simulation time `time`, heading for `target`, except in the last
    /// `freeze_time` seconds before set-down, when the target in use is kept; at set-down the paw
    /// is on the target. Returns the paw's new position.
    pub fn advance(&mut self, time: f64, target: SetDownTarget, freeze_time: f64) -> Vector3<f64> {
        let frozen = self.set_down_time - self.time < freeze_time;
        let target = match self.target {
            Some(kept) if frozen => kept,
            _ => target,
        };
        self.target = Some(target);
        let elapsed = time - self.time;
        let remaining = self.set_down_time - self.time;
        if elapsed >= remaining - TIME_SLACK {
            (self.position, self.velocity, self.time) = (target.position, target.velocity, time);
            return self.position;
        }
        let horizontal = HermiteSegment {
            start: self.position.xy(),
            start_velocity: self.velocity.xy(),
            end: target.position.xy(),
            end_velocity: target.velocity.xy(),
            duration: remaining,
        };
        let (height, climb) = self.vertical(time, &target);
        let (planar, planar_velocity) = (horizontal.value(elapsed), horizontal.velocity(elapsed));
        self.position = Vector3::new(planar.x, planar.y, height);
        self.velocity = Vector3::new(planar_velocity.x, planar_velocity.y, climb);
        self.time = time;
        self.position
    }

    /// Height and vertical speed at `time`: rising to the apex until the middle of the air time,
    /// falling to the target after it.
    fn vertical(&self, time: f64, target: &SetDownTarget) -> (f64, f64) {
        let apex = self.apex_height.max(target.position.z);
        let segment = if time <= self.apex_time {
            HermiteSegment {
                start: self.position.z,
                start_velocity: self.velocity.z,
                end: apex,
                end_velocity: 0.0,
                duration: self.apex_time - self.time,
            }
        } else {
            let (start, start_velocity, start_time) = if self.time < self.apex_time {
                (apex, 0.0, self.apex_time)
            } else {
                (self.position.z, self.velocity.z, self.time)
            };
            let segment = HermiteSegment {
                start,
                start_velocity,
                end: target.position.z,
                end_velocity: target.velocity.z,
                duration: self.set_down_time - start_time,
            };
            return (segment.value(time - start_time), segment.velocity(time - start_time));
        };
        (segment.value(time - self.time), segment.velocity(time - self.time))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FRAME: f64 = 0.008;

    fn target() -> SetDownTarget {
        SetDownTarget { position: Vector3::new(0.03, 0.07, 0.0), velocity: Vector3::new(-0.2, 0.0, -0.15) }
    }

    fn lift_off() -> AirPath {
        AirPath::lift_off(Vector3::new(-0.02, 0.07, 0.0), Vector3::new(-0.2, 0.0, 0.15), 1.0, 0.176, 0.02)
    }

    #[test]
    fn with_a_steady_target_the_path_is_the_cubic_planned_at_lift_off() {
        let mut path = lift_off();
        let planned = HermiteSegment {
            start: Vector3::new(-0.02, 0.07, 0.0).xy(),
            start_velocity: Vector3::new(-0.2, 0.0, 0.0).xy(),
            end: target().position.xy(),
            end_velocity: target().velocity.xy(),
            duration: 0.176,
        };
        for frame in 1..=22 {
            let time = 1.0 + FRAME * f64::from(frame);
            let paw = path.advance(time, target(), 0.0);
            assert!((paw.xy() - planned.value(time - 1.0)).norm() < 1e-12, "frame {frame}");
            assert!((-1e-12..=0.02 + 1e-12).contains(&paw.z), "{paw:?}");
            if frame == 11 {
                assert!((paw.z - 0.02).abs() < 1e-12, "the top of the path is at the lift bound");
            }
        }
        assert!(path.is_down() && (path.position() - target().position).norm() < 1e-12);
    }

    #[test]
    fn a_moved_target_bends_the_path_without_a_jump_and_is_frozen_near_set_down() {
        let (mut steady, mut moved) = (lift_off(), lift_off());
        let shifted = SetDownTarget { position: target().position + Vector3::new(0.02, 0.0, 0.0), ..target() };
        let mut largest_step: f64 = 0.0;
        let mut previous = moved.position();
        for frame in 1..=22 {
            let time = 1.0 + FRAME * f64::from(frame);
            steady.advance(time, target(), 0.02);
            let paw = moved.advance(time, if frame < 10 { target() } else { shifted }, 0.02);
            largest_step = largest_step.max((paw - previous).norm());
            previous = paw;
            if frame == 21 {
                moved.advance(time + 1e-3, target(), 0.02);
            }
        }
        assert!(largest_step < 0.01, "{largest_step}");
        assert!((moved.position() - shifted.position).norm() < 1e-12, "the frozen target is kept to the end");
    }
}
