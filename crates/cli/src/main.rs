//! The `cmpack` command. Each subcommand lives in its own file under `commands/`, in a folder per
//! family; the work is done by the libraries. Every error is reported once, with its context, and exits with code 2.

mod commands;
mod contour_bands;
mod field_chart;
mod figure;
mod output;
mod picture;
mod potential_picture;
mod progress;
mod radial_picture;
mod raster_figure;
mod sonar_picture;
mod values;

use std::process::ExitCode;

use anyhow::Context;
use clap::Parser;

/// CMPack'02 robot soccer for the Sony AIBO, and the tools around it.
#[derive(Debug, Parser)]
#[command(name = "cmpack", version, about)]
struct Cli {
    #[command(subcommand)]
    command: commands::Command,
}

fn main() -> ExitCode {
    #[cfg(unix)]
    end_quietly_on_closed_pipe();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // `--help` and `--version` go to standard output, which can fail like any other output.
        Err(request) if !request.use_stderr() => {
            let printed = request.print().context("cannot write to standard output");
            return finish(printed.and_then(|()| output::flush_stdout()));
        }
        Err(error) => error.exit(),
    };
    // What is still buffered for standard output is written before the command counts as done.
    finish(cli.command.run().and_then(|()| output::flush_stdout()))
}

/// The exit code of a command's `result`, after reporting its error once, with its causes.
fn finish(result: anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::from(2)
        }
    }
}

/// Output piped into a reader that stops early (`cmpack walk ... | head`) ends the command quietly,
/// as it ends other Unix tools, instead of failing on the closed pipe: the Rust runtime ignores
/// SIGPIPE, which turns every later write into an error.
#[cfg(unix)]
fn end_quietly_on_closed_pipe() {
    // SAFETY: restoring a signal's default disposition, before any other thread exists, touches no
    // Rust state.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
