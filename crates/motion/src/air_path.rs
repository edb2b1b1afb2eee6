//! A paw's path through the air, in the walk frame: a Hermite cubic in x and y from lift-off
//! (with the lift velocity) to the target (with the set-down velocity), and in z two Hermite
//! halves that rise to the lift bound and come down again.

use nalgebra::Vector3;

use crate::hermite::HermiteSegment;

/// The part of an air path fixed at lift-off; the target is passed in at each evaluation, since
/// foot placement refines it while the paw is in the air.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirPath {
    /// The paw at lift-off, walk frame, metres.
    pub start: Vector3<f64>,
    /// Its velocity at lift-off, walk frame, m/s.
    pub start_velocity: Vector3<f64>,
    /// Simulation time of lift-off, seconds.
    pub lift_off_time: f64,
    /// Time in the air, seconds.
    pub duration: f64,
    /// Height of the path's top above the ground, metres.
    pub apex_height: f64,
}

impl AirPath {
    /// Simulation time of set-down, seconds.
    pub fn set_down_time(&self) -> f64 {
        self.lift_off_time + self.duration
    }

    /// The paw at simulation time `time` on its way to `target`, where it should arrive with
    /// `target_velocity` (walk frame).
    pub fn position(&self, time: f64, target: Vector3<f64>, target_velocity: Vector3<f64>) -> Vector3<f64> {
        let elapsed = time - self.lift_off_time;
        let horizontal = HermiteSegment {
            start: self.start.xy(),
            start_velocity: self.start_velocity.xy(),
            end: target.xy(),
            end_velocity: target_velocity.xy(),
            duration: self.duration,
        }
        .value(elapsed);
        let half = self.duration / 2.0;
        let apex = self.apex_height.max(self.start.z).max(target.z);
        let height = if elapsed < half {
            HermiteSegment {
                start: self.start.z,
                start_velocity: self.start_velocity.z,
                end: apex,
                end_velocity: 0.0,
                duration: half,
            }
            .value(elapsed)
        } else {
            HermiteSegment {
                start: apex,
                start_velocity: 0.0,
                end: target.z,
                end_velocity: target_velocity.z,
                duration: half,
            }
            .value(elapsed - half)
        };
        Vector3::new(horizontal.x, horizontal.y, height)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_path_leaves_the_start_tops_out_at_the_bound_and_lands_on_the_target() {
        let path = AirPath {
            start: Vector3::new(-0.02, 0.07, 0.0),
            start_velocity: Vector3::new(-0.2, 0.0, 0.15),
            lift_off_time: 1.0,
            duration: 0.18,
            apex_height: 0.02,
        };
        let (target, target_velocity) = (Vector3::new(0.03, 0.07, 0.0), Vector3::new(-0.2, 0.0, -0.15));
        assert!((path.position(1.0, target, target_velocity) - path.start).norm() < 1e-12);
        assert!((path.position(1.09, target, target_velocity).z - 0.02).abs() < 1e-12);
        assert!((path.position(1.18, target, target_velocity) - target).norm() < 1e-12);
        for step in 0..=18 {
            let z = path.position(1.0 + 0.01 * f64::from(step), target, target_velocity).z;
            assert!((-1e-12..=0.02 + 1e-12).contains(&z), "{z}");
        }
    }
}
