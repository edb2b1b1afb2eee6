//! The commands that can run long show a progress bar on a terminal and nothing at all when
//! standard error is a pipe or a file: logs get the results and the errors only.

use std::process::Command;

fn cmpack(arguments: &[&str], directory: &std::path::Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).current_dir(directory).args(arguments).output().unwrap()
}

#[test]
fn no_progress_is_written_when_standard_error_is_not_a_terminal() {
    let directory = tempfile::tempdir().unwrap();
    let long_commands: [&[&str]; 5] = [
        &["eval", "vision", "--frames", "20"],
        &["eval", "localization", "--seconds", "1"],
        &["tournament", "--matches", "2", "--half-minutes", "0.02", "--perception", "modelled", "-o", "r.jsonl"],
        &["match", "--half-minutes", "0.02", "--perception", "modelled"],
        &["plot", "radial", "--seconds", "0.5", "-o", "radial.png"],
    ];
    for arguments in long_commands {
        let output = cmpack(arguments, directory.path());
        assert!(output.status.success(), "{arguments:?}: {}", String::from_utf8_lossy(&output.stderr));
        assert_eq!(String::from_utf8_lossy(&output.stderr), "", "{arguments:?} wrote progress to a pipe");
    }
}

#[test]
fn a_terminal_sees_the_bar() {
    let script = std::path::Path::new("/usr/bin/script");
    if !script.is_file() {
        use std::io::Write;
        let _ = writeln!(std::io::stderr(), "SKIPPED a_terminal_sees_the_bar: {} is absent", script.display());
        return;
    }
    let command = format!("{} eval vision --frames 200", env!("CARGO_BIN_EXE_cmpack"));
    let output = Command::new(script).args(["-qec", &command, "/dev/null"]).output().unwrap();
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let shown = String::from_utf8_lossy(&output.stdout);
    assert!(shown.contains("/200 frames"), "no bar on the terminal: {shown}");
}
