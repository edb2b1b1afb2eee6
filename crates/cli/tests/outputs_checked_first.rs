//! Every output path is checked before any work: a later path that cannot be written is refused
//! at once with exit code 2, and the earlier outputs are not left behind.

use std::path::Path;
use std::process::Command;

/// Runs `cmpack` in `folder`.
fn cmpack_in(folder: &Path, arguments: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).current_dir(folder).args(arguments).output().expect("cmpack runs")
}

#[test]
fn a_bad_later_output_leaves_no_earlier_output_and_nothing_is_printed_first() {
    let folder = tempfile::tempdir().unwrap();
    let shipped = |name: &str| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/vision").join(name);
    let (table, colors) = (shipped("rendered.tm"), shipped("rendered.col"));
    let made = cmpack_in(folder.path(), &["render", "--pose", "0,0,0", "-o", "view.png", "--yuv", "view.yuv"]);
    assert!(made.status.success(), "{}", String::from_utf8_lossy(&made.stderr));
    let cases: [(Vec<&str>, &[&str], &str); 5] = [
        (
            vec!["segment", "view.yuv", "--size", "176x144", "--thresholds", table.to_str().unwrap(), "--colors"],
            &[colors.to_str().unwrap(), "--cmap", "cmap.png", "--classes", "classes.png", "--regions", "nodir/r.json"],
            "--regions nodir/r.json",
        ),
        (vec!["render", "--pose", "0,0,0", "-o", "new_view.png"], &["--yuv", "nodir/v.yuv"], "--yuv nodir/v.yuv"),
        (vec!["walk", "--velocity", "0.1,0,0", "--seconds", "1"], &["--trace", "nodir/t.csv"], "--trace nodir/t.csv"),
        (vec!["motion", "forward_kick"], &["--trace", "nodir/t.csv"], "--trace nodir/t.csv"),
        (vec!["eval", "vision", "--frames", "1"], &["-o", "nodir/e.json"], "--output nodir/e.json"),
    ];
    for (mut arguments, rest, named) in cases {
        arguments.extend(rest);
        let output = cmpack_in(folder.path(), &arguments);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{arguments:?}: {stderr}");
        assert!(stderr.contains(named) && stderr.contains("does not exist"), "{arguments:?}: {stderr}");
        assert!(output.stdout.is_empty(), "{arguments:?} printed before it failed");
    }
    for earlier in ["cmap.png", "classes.png", "new_view.png"] {
        assert!(!folder.path().join(earlier).exists(), "{earlier} was left behind");
    }
}
