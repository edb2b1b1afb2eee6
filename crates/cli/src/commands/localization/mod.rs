//! The localization's command (`localize`), its observation log, and the filters' setup it shares
//! with `eval localization`.

pub mod filter_setup;
pub mod localize;
mod observation_log;
