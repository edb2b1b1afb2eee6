//! `cmpack bench ik`: closed-form leg IK solutions per second on one core.

use std::hint::black_box;
use std::time::Instant;

use crate::output::say;
use crate::values::number_above;
use anyhow::Result;
use clap::Args;
use cmpack_aibo::LegGeometry;
use cmpack_motion::IkWorkload;

/// The longest measurement, seconds.
const MAX_SECONDS: f64 = 3600.0;
/// Lattice points per joint for the IK targets (12^3 per leg).
const SAMPLES_PER_JOINT: usize = 12;

/// Times the leg IK over targets spread across every leg's workspace.
#[derive(Debug, Args)]
pub struct BenchIkArgs {
    /// Wall-clock time to measure for, seconds.
    #[arg(long, default_value_t = 2.0, allow_hyphen_values = true, value_parser = number_above(0.0, MAX_SECONDS))]
    seconds: f64,
}

impl BenchIkArgs {
    /// Solves until the time is up and prints `solutions_per_second`.
    pub fn run(self) -> Result<()> {
        let seconds = self.seconds;
        let workload = IkWorkload::new(&LegGeometry::default(), SAMPLES_PER_JOINT);
        let started = Instant::now();
        let mut solutions: u64 = 0;
        while started.elapsed().as_secs_f64() < seconds {
            black_box(workload.solve_pass());
            solutions += workload.solutions_per_pass() as u64;
        }
        say!("solutions_per_second: {:.0}", solutions as f64 / started.elapsed().as_secs_f64());
        Ok(())
    }
}
