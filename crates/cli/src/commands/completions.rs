//! `cmpack completions SHELL`: the shell's completion script for every cmpack command and option,
//! written to standard output (clap_complete).

use anyhow::{Context, Result};
use clap::{Args, CommandFactory};
use clap_complete::Shell;

use crate::output::say_part;

/// Writes a completion script, e.g. `cmpack completions bash > ~/.local/share/bash-completion/completions/cmpack`.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell the script is for.
    #[arg(value_enum)]
    shell: Shell,
}

impl CompletionsArgs {
    /// Prints the script.
    pub fn run(self) -> Result<()> {
        let mut script = Vec::new();
        clap_complete::generate(self.shell, &mut crate::Cli::command(), "cmpack", &mut script);
        say_part!("{}", String::from_utf8(script).context("the completion script is not UTF-8")?);
        Ok(())
    }
}
