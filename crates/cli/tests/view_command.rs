//! `cmpack view` and `cmpack match --html` as a user runs them, without a browser: the page the
//! match writes is the page `view` writes from its replay, byte for byte; it holds its data and
//! refers to nothing outside itself; bad arguments are exit code 2 and a message, and leave no
//! page behind.

use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

/// The JSON document inside the page's `cmpack-meta` script element.
fn page_meta(html: &str) -> serde_json::Value {
    let opening = "<script type=\"application/json\" id=\"cmpack-meta\">";
    let start = html.find(opening).expect("the document's element") + opening.len();
    let end = start + html[start..].find("</script>").expect("the element's end");
    serde_json::from_str(&html[start..end]).expect("the document is JSON")
}

#[test]
fn the_match_writes_the_page_view_writes_from_its_replay() {
    let directory = tempfile::tempdir().unwrap();
    let (replay, page, again) =
        (directory.path().join("m.replay"), directory.path().join("m.html"), directory.path().join("again.html"));
    let arguments = ["match", "--half-minutes", "0.1", "--players", "1", "--perception", "modelled", "--seed", "2"];
    let played =
        cmpack(&[&arguments[..], &["-o", replay.to_str().unwrap(), "--html", page.to_str().unwrap()]].concat());
    assert!(played.status.success(), "{}", String::from_utf8_lossy(&played.stderr));
    let viewed = cmpack(&["view", replay.to_str().unwrap(), "-o", again.to_str().unwrap()]);
    assert!(viewed.status.success(), "{}", String::from_utf8_lossy(&viewed.stderr));
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html == std::fs::read_to_string(&again).unwrap(), "the two pages differ");
    assert!(html.starts_with("<!DOCTYPE html>") && html.trim_end().ends_with("</html>"));
    for outside in ["http:", "https:", " src=", "<link", "@import", "url("] {
        assert!(!html.contains(outside), "the page refers to something outside it: {outside}");
    }
    let meta = page_meta(&html);
    assert_eq!(meta["header"]["seed"], 2);
    assert_eq!(meta["header"]["perception"], "modelled");
    assert_eq!(meta["header"]["players"].as_array().map(Vec::len), Some(2));
    let frames = meta["frames"].as_u64().unwrap();
    assert!(frames > 25 * 12, "{frames} frames in 2 x 6 s");
    let kinds: Vec<&str> =
        meta["events"].as_array().unwrap().iter().filter_map(|event| event["kind"].as_str()).collect();
    assert_eq!((kinds.first(), kinds.last()), (Some(&"half_started"), Some(&"finished")));
    assert!(html.contains("<title>cmpack: cmpack "), "the title names the teams");
}

#[test]
fn bad_arguments_are_refused_and_leave_no_page() {
    let directory = tempfile::tempdir().unwrap();
    let page = directory.path().join("page.html");
    let page_path = page.to_str().unwrap();
    let not_a_replay = directory.path().join("notes.replay");
    std::fs::write(&not_a_replay, "some notes\n").unwrap();
    let notes = not_a_replay.to_str().unwrap();
    for (arguments, expected) in [
        (vec!["view", "/nonexistent.replay", "-o", page_path], "/nonexistent.replay: cannot open"),
        (vec!["view", notes, "-o", page_path], "notes.replay: not a cmpack replay"),
        (vec!["view", notes, "-o", "/nonexistent/page.html"], "--output /nonexistent/page.html"),
        (vec!["view", notes, "-o", notes], "is the same file as the replay"),
        (vec!["view", notes], "--output <MATCH.html>"),
        (vec!["match", "--html", "/nonexistent/page.html"], "--html /nonexistent/page.html"),
        (vec!["match", "-o", page_path, "--html", page_path], "is the same file as --output"),
    ] {
        let output = cmpack(&arguments);
        assert_eq!(output.status.code(), Some(2), "{arguments:?}");
        let message = String::from_utf8_lossy(&output.stderr);
        assert!(message.contains(expected), "{arguments:?}: {message}");
        assert!(!page.exists(), "{arguments:?} left a page");
    }
    assert_eq!(std::fs::read_to_string(&not_a_replay).unwrap(), "some notes\n", "the replay is untouched");
    assert_eq!(std::fs::read_dir(directory.path()).unwrap().count(), 1, "nothing else was written");
}
