//! Running Debian's `chromium` headless on a page, as the viewer's test does: each run in a fresh
//! profile, offline (no background networking, QUIC, sync, component updates or first-run pages),
//! with the page's console written to stderr so that any message or uncaught error can be found.
//! Without chromium the test reports itself skipped, on the terminal, except under CI, where that
//! is a failure.

pub mod page_reading;
pub mod replay_page;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Where Debian installs it (`.ci/run` installs it when it is missing).
const CHROMIUM: &str = "/usr/bin/chromium";
/// The window every run has, CSS pixels (one device pixel each).
pub const WINDOW: (u32, u32) = (1400, 900);
/// A run that takes longer than this has hung.
const RUN_LIMIT: Duration = Duration::from_secs(90);

/// The browser, or `None` (after saying so) when it is absent outside CI.
pub fn chromium(test_name: &str) -> Option<PathBuf> {
    let path = PathBuf::from(CHROMIUM);
    if path.is_file() {
        return Some(path);
    }
    if std::env::var("CI").is_ok_and(|value| value == "true") {
        panic!("{test_name}: {CHROMIUM} is missing under CI (.ci/run installs Debian's chromium)");
    }
    // Written to the stream itself, not through `eprintln!`, which the test harness captures and
    // shows only for a failing test: a user running `cargo test` sees that the page went unchecked.
    let _ = writeln!(std::io::stderr(), "SKIPPED {test_name}: {CHROMIUM} is absent (apt-get install chromium)");
    None
}

/// What a run left: standard output and the page's console lines.
pub struct Run {
    /// Standard output (the DOM, for `--dump-dom`).
    pub stdout: String,
    /// Every line of the page's console (messages and uncaught errors).
    pub console: Vec<String>,
}

/// Opens `page` at `fragment` in `browser`, lets its scripts run, and does `action`
/// (`--dump-dom`, or `--screenshot=PATH`).
pub fn run(browser: &Path, page: &Path, fragment: &str, action: &str) -> Run {
    let profile = tempfile::tempdir().unwrap();
    let url = format!("file://{}#{fragment}", page.canonicalize().unwrap().display());
    let mut child = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-quic",
            "--no-first-run",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            "--force-device-scale-factor=1",
            "--enable-logging=stderr",
            "--v=0",
            "--virtual-time-budget=3000",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg(format!("--window-size={},{}", WINDOW.0, WINDOW.1))
        .arg(action)
        .arg(&url)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Read while it runs: a page's DOM fills a pipe long before the browser ends.
    let reader = |mut pipe: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut text = Vec::new();
            pipe.read_to_end(&mut text).unwrap();
            String::from_utf8_lossy(&text).into_owned()
        })
    };
    let stdout = reader(Box::new(child.stdout.take().unwrap()));
    let stderr = reader(Box::new(child.stderr.take().unwrap()));
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if started.elapsed() > RUN_LIMIT {
            child.kill().unwrap();
            panic!("chromium on {url} did not finish in {RUN_LIMIT:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let (stdout, stderr) = (stdout.join().unwrap(), stderr.join().unwrap());
    assert!(status.success(), "chromium on {url}: {stderr}");
    let console = stderr.lines().filter(|line| line.contains(":CONSOLE")).map(str::to_owned).collect();
    Run { stdout, console }
}
