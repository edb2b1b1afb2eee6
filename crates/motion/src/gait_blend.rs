//! Smooth switching between parameter sets: every number moves from the old set to the new one
//! along a rest-to-rest ease over the blend time.

use crate::hermite::smooth_step;
use crate::walk_parameters::{BuiltinGait, WalkParameters};

/// The sets the engine chooses between: one for walking, one for turning at high rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitSet {
    /// Used unless the requested turn rate is large.
    pub normal: WalkParameters,
    /// Used when the requested turn rate exceeds the settings' threshold.
    pub large_rotation: WalkParameters,
}

impl Default for GaitSet {
    /// The shipped trot and large-rotation sets.
    fn default() -> Self {
        Self {
            normal: WalkParameters::builtin(BuiltinGait::Trot),
            large_rotation: WalkParameters::builtin(BuiltinGait::LargeRotation),
        }
    }
}

/// A blend in progress (or finished) from one parameter set to another.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitBlend {
    from: WalkParameters,
    to: WalkParameters,
    started: f64,
    duration: f64,
}

impl GaitBlend {
    /// Steady on `parameters`; later switches take `duration` seconds.
    pub fn steady(parameters: WalkParameters, duration: f64) -> Self {
        Self { from: parameters, to: parameters, started: f64::NEG_INFINITY, duration }
    }

    /// The parameters in force at simulation time `time`.
    pub fn current(&self, time: f64) -> WalkParameters {
        let fraction = (time - self.started) / self.duration;
        if fraction >= 1.0 { self.to } else { self.from.blend(&self.to, smooth_step(fraction)) }
    }

    /// Starts blending from the parameters in force at `time` towards `parameters` (nothing
    /// happens when they are already the target).
    pub fn switch_to(&mut self, parameters: &WalkParameters, time: f64) {
        if *parameters != self.to {
            self.from = self.current(time);
            self.to = *parameters;
            self.started = time;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_switch_moves_each_number_smoothly_from_old_to_new() {
        let (trot, turn) =
            (WalkParameters::builtin(BuiltinGait::Trot), WalkParameters::builtin(BuiltinGait::LargeRotation));
        let mut blend = GaitBlend::steady(trot, 0.5);
        blend.switch_to(&turn, 1.0);
        assert_eq!(blend.current(1.0).period, trot.period);
        let halfway = blend.current(1.25).period;
        assert!((halfway - (trot.period + turn.period) / 2.0).abs() < 1e-12);
        assert_eq!(blend.current(1.5), turn);
    }
}
