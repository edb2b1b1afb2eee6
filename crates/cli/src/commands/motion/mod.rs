//! The motion system's commands (`ik`, `fk`, `walk`, `motion`) and the options they share: the
//! body, the legs and the walk engine's setup.

mod body_argument;
pub mod fk;
pub mod ik;
pub mod leg_arguments;
pub mod script;
mod trace_output;
pub mod walk;
pub mod walk_setup;
