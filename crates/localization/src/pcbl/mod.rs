//! Probabilistic Constraint-Based Landmark Localization, the CMPack'02 report's section 2.

pub mod constraints;
mod filter;
mod parameters;

pub use filter::Pcbl;
pub use parameters::PcblParameters;
