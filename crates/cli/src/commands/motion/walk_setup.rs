//! Building a walk engine from the command line: parameter sets by shipped name or file, and
//! settings files.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use cmpack_aibo::Ers210Body;
use cmpack_motion::{BuiltinGait, GaitSet, WalkEngine, WalkParameters, WalkSettings};

use super::body_argument::BodyArgs;

/// The gait walked unless told.
const DEFAULT_GAIT: &str = "trot";

/// The options that choose the gait and the engine's settings.
#[derive(Debug, Args)]
pub struct WalkSetupArgs {
    /// Walk parameter set: a shipped name (crawl, trot, pace, large_rotation) or a TOML file.
    #[arg(long, default_value = DEFAULT_GAIT)]
    params: String,
    /// Parameter set for large turn rates: a shipped name or a TOML file [default: large_rotation
    /// with the shipped trot, else the --params set].
    #[arg(long)]
    rotation_params: Option<String>,
    /// Walk-engine settings TOML file (limits, accelerations, blending); unset keys keep their defaults.
    #[arg(long)]
    settings: Option<PathBuf>,
    #[command(flatten)]
    body: BodyArgs,
}

impl Default for WalkSetupArgs {
    /// The shipped trot with the built-in settings and body, as with no options given.
    fn default() -> Self {
        Self { params: DEFAULT_GAIT.to_owned(), rotation_params: None, settings: None, body: BodyArgs::default() }
    }
}

impl WalkSetupArgs {
    /// The normal and large-rotation parameter sets.
    pub fn gaits(&self) -> Result<GaitSet> {
        let normal = load_parameters(&self.params)?;
        let large_rotation = match (&self.rotation_params, BuiltinGait::from_name(&self.params)) {
            (Some(name_or_path), _) => load_parameters(name_or_path)?,
            (None, Some(BuiltinGait::Trot)) => WalkParameters::builtin(BuiltinGait::LargeRotation),
            (None, _) => normal,
        };
        Ok(GaitSet { normal, large_rotation })
    }

    /// The body numbers.
    pub fn body(&self) -> Result<Ers210Body> {
        self.body.load()
    }

    /// The engine, standing at time 0.
    pub fn engine(&self) -> Result<WalkEngine> {
        let settings = match &self.settings {
            Some(path) => WalkSettings::from_toml_file(path)?,
            None => WalkSettings::default(),
        };
        WalkEngine::new(&self.body()?.legs, self.gaits()?, settings)
            .context("the parameter set's standing pose is out of reach")
    }
}

/// A shipped set by name, or a set read from a TOML file.
pub fn load_parameters(name_or_path: &str) -> Result<WalkParameters> {
    match BuiltinGait::from_name(name_or_path) {
        Some(gait) => Ok(WalkParameters::builtin(gait)),
        None => Ok(WalkParameters::from_toml_file(Path::new(name_or_path))?),
    }
}
