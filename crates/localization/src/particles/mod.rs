//! Monte Carlo localization with sensor resetting: the reference PCBL is measured against.

mod filter;
mod parameters;

pub use filter::ParticleFilter;
pub use parameters::ParticleParameters;
