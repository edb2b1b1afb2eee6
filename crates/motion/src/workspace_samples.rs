//! A lattice over a leg's joint ranges and the paw positions it reaches: targets for benchmarks
//! and checks that are known to be reachable, without randomness.

use nalgebra::Vector3;

use crate::leg_angles::LegAngles;
use crate::leg_kinematics::LegKinematics;

/// `samples_per_joint^3` angle triples evenly spread over the joint limits (ends included), with
/// the paw position each reaches in the body frame.
pub fn workspace_samples(kinematics: &LegKinematics, samples_per_joint: usize) -> Vec<(LegAngles, Vector3<f64>)> {
    let limits = kinematics.limits();
    let steps = samples_per_joint.max(2);
    let at = |joint: usize, index: usize| {
        limits[joint].min + (limits[joint].max - limits[joint].min) * index as f64 / (steps - 1) as f64
    };
    let mut samples = Vec::with_capacity(steps * steps * steps);
    for rotator in 0..steps {
        for shoulder in 0..steps {
            for knee in 0..steps {
                let angles = LegAngles { rotator: at(0, rotator), shoulder: at(1, shoulder), knee: at(2, knee) };
                samples.push((angles, kinematics.paw_in_body(angles)));
            }
        }
    }
    samples
}
