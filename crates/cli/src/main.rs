//! The `cmpack` command. Each subcommand lives in its own file under `commands/`;
//! every error is reported once, with its context, and exits with code 2.

mod commands;
mod corridor_walk;
mod output;
mod picture;
mod radial_picture;
mod rendered_table;
mod sonar_picture;
mod values;

use std::process::ExitCode;

use clap::Parser;

/// CMPack'02 robot soccer for the Sony AIBO, and the tools around it.
#[derive(Debug, Parser)]
#[command(name = "cmpack", version, about)]
struct Cli {
    #[command(subcommand)]
    command: commands::Command,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command.run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::from(2)
        }
    }
}
