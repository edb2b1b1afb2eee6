//! The `--body` option: the ERS-210 numbers (leg vectors, joint limits) from a file, or the defaults.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use cmpack_aibo::Ers210Body;

/// Where the body numbers come from.
#[derive(Debug, Default, Args)]
pub struct BodyArgs {
    /// ERS-210 body TOML file (leg vectors, joint limits, head); unset keys keep the built-in numbers.
    #[arg(long)]
    body: Option<PathBuf>,
}

impl BodyArgs {
    /// The body file's numbers, or the defaults.
    pub fn load(&self) -> Result<Ers210Body> {
        match &self.body {
            Some(path) => Ok(Ers210Body::from_toml_file(path)?),
            None => Ok(Ers210Body::default()),
        }
    }
}
