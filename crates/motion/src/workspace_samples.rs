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

/// The IK benchmark's work: every leg's lattice targets, solved in order with each solution as
/// the next one's current angles (as a walking leg would).
#[derive(Debug, Clone)]
pub struct IkWorkload {
    legs: Vec<(LegKinematics, Vec<Vector3<f64>>)>,
}

impl IkWorkload {
    /// Given targets (in the body frame) for each leg model, solved in the order given.
    pub fn from_targets(legs: Vec<(LegKinematics, Vec<Vector3<f64>>)>) -> Self {
        Self { legs }
    }

    /// The lattice targets of the four legs of `geometry`.
    pub fn new(geometry: &cmpack_aibo::LegGeometry, samples_per_joint: usize) -> Self {
        let legs = LegKinematics::all(geometry)
            .into_iter()
            .map(|kinematics| {
                let targets =
                    workspace_samples(&kinematics, samples_per_joint).into_iter().map(|(_, paw)| paw).collect();
                (kinematics, targets)
            })
            .collect();
        Self { legs }
    }

    /// Targets solved by one pass.
    pub fn solutions_per_pass(&self) -> usize {
        self.legs.iter().map(|(_, targets)| targets.len()).sum()
    }

    /// Solves every target once; returns the sum of the knee angles, so that the work cannot be
    /// optimised away.
    pub fn solve_pass(&self) -> f64 {
        let mut knee_sum = 0.0;
        for (kinematics, targets) in &self.legs {
            let mut near = LegAngles::default();
            for target in targets {
                if let Ok(angles) = kinematics.inverse(std::hint::black_box(*target), near) {
                    near = angles;
                    knee_sum += angles.knee;
                }
            }
        }
        knee_sum
    }
}
