//! Progress bars for the commands that can run long (match, tournament, eval, fit, learn, plot),
//! all alike: drawn on standard error, and not at all when standard error is not a terminal
//! (indicatif's standard-error target hides itself then), so that logs and pipes get only results.

use std::time::Duration;

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};

/// How often a spinner redraws itself.
const SPINNER_TICK: Duration = Duration::from_millis(120);

/// A bar of `length` steps counted in `unit` ("matches", "frames"), with the time gone and left
/// and the bar's message after them.
pub fn counting_bar(length: u64, unit: &str) -> Result<ProgressBar> {
    templated_bar(length, &format!("{{bar:30}} {{pos}}/{{len}} {unit}  {{elapsed}} elapsed, {{eta}} left  {{msg}}"))
}

/// A bar of `length` steps drawn by an indicatif `template`, for a command that says more than a count.
pub fn templated_bar(length: u64, template: &str) -> Result<ProgressBar> {
    let style = ProgressStyle::with_template(template).context("the progress bar's template")?;
    Ok(ProgressBar::new(length).with_style(style))
}

/// A spinner saying `message` with the time gone, for work whose length is not known ahead.
pub fn spinner(message: &str) -> Result<ProgressBar> {
    let style = ProgressStyle::with_template("{spinner} {msg}  {elapsed}").context("the spinner's template")?;
    let spinner = ProgressBar::new_spinner().with_style(style).with_message(message.to_owned());
    spinner.enable_steady_tick(SPINNER_TICK);
    Ok(spinner)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_templates_are_valid() {
        assert_eq!(counting_bar(3, "frames").unwrap().length(), Some(3));
        assert!(templated_bar(1, "{bar:30} {msg}").is_ok());
        spinner("walking").unwrap().finish_and_clear();
    }
}
