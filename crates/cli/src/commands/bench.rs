//! `cmpack bench`: speed budgets measured on this machine.

use std::hint::black_box;
use std::time::Instant;

use anyhow::{Result, bail};
use clap::Subcommand;
use cmpack_aibo::LegGeometry;
use cmpack_motion::IkWorkload;

/// Lattice points per joint for the IK targets (12^3 per leg).
const SAMPLES_PER_JOINT: usize = 12;

/// What to measure.
#[derive(Debug, Subcommand)]
pub enum BenchTarget {
    /// Closed-form leg IK solutions per second on one core (targets spread over each leg's
    /// workspace); build with --release for meaningful figures.
    Ik {
        /// Wall-clock time to measure for, seconds.
        #[arg(long, default_value_t = 2.0)]
        seconds: f64,
    },
}

impl BenchTarget {
    /// Runs the benchmark and prints its figure.
    pub fn run(self) -> Result<()> {
        match self {
            BenchTarget::Ik { seconds } => bench_ik(seconds),
        }
    }
}

fn bench_ik(seconds: f64) -> Result<()> {
    if !(seconds.is_finite() && seconds > 0.0) {
        bail!("--seconds must be a positive number, not {seconds}");
    }
    let workload = IkWorkload::new(&LegGeometry::default(), SAMPLES_PER_JOINT);
    let started = Instant::now();
    let mut solutions: u64 = 0;
    while started.elapsed().as_secs_f64() < seconds {
        black_box(workload.solve_pass());
        solutions += workload.solutions_per_pass() as u64;
    }
    println!("solutions_per_second: {:.0}", solutions as f64 / started.elapsed().as_secs_f64());
    Ok(())
}
