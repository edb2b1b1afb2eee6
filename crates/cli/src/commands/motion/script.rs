//! `cmpack motion`: a script played through the motion state machine, from standing back to standing.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Result, bail};
use clap::Args;
use cmpack_motion::{
    BuiltinScript, MotionRequest, MotionScript, MotionSettings, MotionStateKind, MotionStateMachine, TraceRecorder,
};

use super::trace_output::{RunKind, report};
use super::walk_setup::WalkSetupArgs;
use crate::output::{check_output_paths, say};

/// Standing time allowed around the script (transitions in and out), seconds.
const SETTLING_ALLOWANCE: f64 = 5.0;

/// Arguments of `cmpack motion`.
#[derive(Debug, Args)]
pub struct MotionArgs {
    /// A shipped script (forward_kick, side_kick_left, side_kick_right, head_kick, trap, get_up) or a script file.
    script: String,
    /// Write a CSV row per 8 ms frame here (the columns of `cmpack walk --trace`).
    #[arg(long)]
    trace: Option<PathBuf>,
    /// Motion state machine settings TOML file; unset keys keep their defaults.
    #[arg(long)]
    motion_settings: Option<PathBuf>,
    #[command(flatten)]
    setup: WalkSetupArgs,
}

/// Plays the script and reports it.
pub fn run(args: MotionArgs) -> Result<()> {
    check_output_paths(&[(args.trace.as_deref(), "--trace")])?;
    let script = match BuiltinScript::from_name(&args.script) {
        Some(builtin) => MotionScript::builtin(builtin),
        None if Path::new(&args.script).is_file() => {
            MotionScript::from_file(Path::new(&args.script), &args.setup.body()?)?
        }
        None => {
            let shipped: Vec<_> = BuiltinScript::ALL.iter().map(|script| script.name()).collect();
            bail!("`{}` is neither a shipped script ({}) nor a script file", args.script, shipped.join(", "));
        }
    };
    let settings = match &args.motion_settings {
        Some(path) => MotionSettings::from_toml_file(path)?,
        None => MotionSettings::default(),
    };
    let duration = script.duration();
    let mut machine = MotionStateMachine::new(args.setup.engine()?, settings)?;
    let mut recorder = TraceRecorder::new(machine.engine().kinematics().clone());
    machine.request(MotionRequest::Play(Arc::new(script)));
    let frame_period = machine.engine().settings().frame_period;
    let most_frames = ((duration + SETTLING_ALLOWANCE) / frame_period).ceil() as usize;
    let mut played = false;
    for _ in 0..most_frames {
        recorder.record(&machine.step());
        played |= machine.state() == MotionStateKind::Playing;
        if played && machine.state() == MotionStateKind::Standing {
            say!("script: {} ({duration:.3} s)", args.script);
            return report(&recorder, RunKind::Script, args.trace.as_deref());
        }
    }
    bail!("the script did not finish within {:.1} s", duration + SETTLING_ALLOWANCE)
}
