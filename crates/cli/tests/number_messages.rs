//! Every numeric flag refuses a bad value with a message that names the flag and says, in words,
//! what it expects: no Rust type names and no raw parse errors ("invalid digit found in string").

use std::process::Command;

/// Runs `cmpack` with `arguments` and returns its exit code and standard error.
fn refusal(arguments: &[&str]) -> (Option<i32>, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap();
    (output.status.code(), String::from_utf8_lossy(&output.stderr).into_owned())
}

#[test]
fn bad_numbers_are_refused_in_words_naming_the_flag() {
    let whole = "expected a whole number from";
    let decimal = "expected a number";
    let cases: &[(&[&str], &str, &str)] = &[
        (&["fit", "perception", "--frames", "-8"], "--frames", whole),
        (&["fit", "perception", "--seed", "-1"], "--seed", whole),
        (&["fit", "observations", "--frames", "0"], "--frames", whole),
        (&["fit", "observations", "--seed", "x"], "--seed", whole),
        (&["match", "--seed", "-1"], "--seed", whole),
        (&["match", "--half-minutes", "abc"], "--half-minutes", decimal),
        (&["match", "--players", "9"], "--players", whole),
        (&["match", "--threads", "0"], "--threads", whole),
        (&["tournament", "--matches", "-3"], "--matches", whole),
        (&["tournament", "--seed", "1.5"], "--seed", whole),
        (&["tournament", "--threads", "many"], "--threads", whole),
        (&["render", "--seed", "-2", "-o", "v.png"], "--seed", whole),
        (&["localize", "--seed", "-1"], "--seed", whole),
        (&["localize", "--particles", "0"], "--particles", whole),
        (&["sonar", "--draw-scale", "0", "frame.png"], "--draw-scale", whole),
        (&["segment", "--min-area", "-1", "frame.png"], "--min-area", whole),
        (&["learn", "--falloff", "3"], "--falloff", decimal),
        (&["eval", "vision", "--frames", "0"], "--frames", whole),
        (&["eval", "vision", "--seed", "-5"], "--seed", whole),
        (&["eval", "localization", "--seconds", "-1"], "--seconds", decimal),
        (&["eval", "localization", "--seed", "e"], "--seed", whole),
        (&["eval", "localization", "--runs", "0"], "--runs", whole),
        (&["walk", "--velocity", "0,0,0", "--seconds", "abc"], "--seconds", decimal),
        (&["plot", "radial", "--seconds", "0"], "--seconds", decimal),
        (&["plot", "radial", "--corridor-width", "-1"], "--corridor-width", decimal),
        (&["plot", "radial", "--seed", "-1"], "--seed", whole),
        (&["plot", "radial", "--size", "5"], "--size", whole),
        (&["plot", "radial", "--extent", "nan"], "--extent", decimal),
        (&["bench", "ik", "--seconds", "-1"], "--seconds", decimal),
        (&["bench", "vision", "--iterations", "0", "frame.png"], "--iterations", whole),
    ];
    for &(arguments, flag, expected) in cases {
        let (code, message) = refusal(arguments);
        assert_eq!(code, Some(2), "{arguments:?}: {message}");
        assert!(message.contains(&format!("for '{flag} ")), "{arguments:?} does not name {flag}: {message}");
        assert!(message.contains(expected), "{arguments:?} does not say what it expects: {message}");
        for raw in ["u8", "u16", "u32", "u64", "f64", "invalid digit", "float literal", "is not in"] {
            assert!(!message.contains(raw), "{arguments:?} shows `{raw}`: {message}");
        }
    }
}
