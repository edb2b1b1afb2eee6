//! How a walking body slips: what it achieves is its walk engine's odometry with each component
//! (forward, sideways, turn) scaled by its own factor near 1, drawn anew every so often, since a
//! paw that slips does so for a whole step rather than for one 8 ms frame.

use cmpack_config::{InvalidField, checks};
use cmpack_geometry::Isometry2;
use cmpack_geometry::frames::Robot;
use rand::Rng;
use rand::RngExt;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

/// The slip's size and how long one slip lasts (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WalkSlip {
    /// Deviation of each component's factor from 1 (0.1: a tenth of the motion, either way).
    pub deviation: f64,
    /// The factors are drawn anew this often, seconds.
    pub redraw_period: f64,
}

impl Default for WalkSlip {
    fn default() -> Self {
        Self { deviation: 0.1, redraw_period: 0.5 }
    }
}

impl WalkSlip {
    /// The deviation is zero or more, the period positive; `field` prefixes the names.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        checks::non_negative(&format!("{field}.deviation"), self.deviation)?;
        checks::positive(&format!("{field}.redraw_period"), self.redraw_period)
    }
}

/// The slip of one body as it walks.
#[derive(Debug, Clone, PartialEq)]
pub struct SlippingBody {
    slip: WalkSlip,
    factors: [f64; 3],
    next_redraw: f64,
}

impl SlippingBody {
    /// A body that has not slipped yet.
    pub fn new(slip: WalkSlip) -> Self {
        Self { slip, factors: [1.0; 3], next_redraw: 0.0 }
    }

    /// What the body achieves at `time` when its walk engine reports `odometry` (the new robot
    /// frame in the old).
    pub fn achieved<R: Rng + ?Sized>(
        &mut self,
        time: f64,
        odometry: &Isometry2<Robot, Robot>,
        rng: &mut R,
    ) -> Isometry2<Robot, Robot> {
        if time >= self.next_redraw {
            for factor in &mut self.factors {
                let normal: f64 = rng.sample(StandardNormal);
                *factor = 1.0 + self.slip.deviation * normal;
            }
            self.next_redraw = time + self.slip.redraw_period;
        }
        let [forward, sideways, turn] = self.factors;
        Isometry2::new(odometry.x() * forward, odometry.y() * sideways, odometry.theta() * turn)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_pcg::Pcg64Mcg;

    #[test]
    fn no_slip_changes_nothing_and_a_slip_holds_for_its_period() {
        let mut rng = Pcg64Mcg::seed_from_u64(1);
        let step = Isometry2::new(0.002, 0.001, 0.01);
        let mut steady = SlippingBody::new(WalkSlip { deviation: 0.0, ..WalkSlip::default() });
        assert_eq!(steady.achieved(0.0, &step, &mut rng), step);
        let mut slipping = SlippingBody::new(WalkSlip::default());
        let first = slipping.achieved(0.0, &step, &mut rng);
        assert_ne!(first, step);
        assert_eq!(slipping.achieved(0.4, &step, &mut rng), first);
        assert_ne!(slipping.achieved(0.5, &step, &mut rng), first);
        let ratios: Vec<f64> = (0..2000)
            .map(|index| slipping.achieved(0.5 * f64::from(index + 2), &step, &mut rng).x() / step.x() - 1.0)
            .collect();
        let deviation = (ratios.iter().map(|r| r * r).sum::<f64>() / ratios.len() as f64).sqrt();
        assert!((deviation - 0.1).abs() < 0.01, "{deviation}");
    }
}
