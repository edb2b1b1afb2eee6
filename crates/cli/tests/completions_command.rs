//! `cmpack completions SHELL` writes a completion script that knows every subcommand.

use std::process::Command;

fn script(shell: &str) -> String {
    let output = Command::new(env!("CARGO_BIN_EXE_cmpack")).args(["completions", shell]).output().unwrap();
    assert!(output.status.success(), "{shell}: {}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout).unwrap()
}

#[test]
fn the_scripts_name_every_subcommand() {
    let bash = script("bash");
    assert!(bash.contains("complete -F _cmpack"), "not a bash completion script");
    for subcommand in ["segment", "see", "sonar", "render", "walk", "match", "tournament", "replay", "completions"] {
        assert!(bash.contains(subcommand), "the bash script lacks {subcommand}");
    }
    assert!(bash.contains("--half-minutes") && bash.contains("--camera"), "the bash script lacks the options");
    assert!(script("zsh").starts_with("#compdef cmpack"));
    assert!(script("fish").contains("complete -c cmpack"));
    let unknown = Command::new(env!("CARGO_BIN_EXE_cmpack")).args(["completions", "tcsh"]).output().unwrap();
    assert_eq!(unknown.status.code(), Some(2));
}
