//! `cmpack eval localization` and `cmpack fit observations` as a user runs them: a short run writes
//! the report in the documented shape and a picture; bad arguments are exit code 2, a message, and
//! no output file.

use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn a_short_modelled_run_reports_both_filters_and_draws_the_paths() {
    let directory = tempfile::tempdir().unwrap();
    let (report, picture) = (directory.path().join("report.json"), directory.path().join("paths.png"));
    let output = cmpack(&[
        "eval",
        "localization",
        "--seconds",
        "6",
        "--seed",
        "4",
        "--perception",
        "modelled",
        "-o",
        report.to_str().unwrap(),
        "--plot",
        picture.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let table = String::from_utf8_lossy(&output.stdout);
    assert!(
        table.contains("pcbl") && table.contains("particles") && table.contains("sensor update, in the run (us)"),
        "{table}"
    );
    let document: serde_json::Value = serde_json::from_slice(&std::fs::read(&report).unwrap()).unwrap();
    assert_eq!(document["seconds"], 6.0);
    assert_eq!(document["seed"], 4);
    assert_eq!(document["perception"], "modelled");
    for filter in ["pcbl", "particles"] {
        let scores = &document["filters"][filter];
        for key in [
            "position_error_mean_m",
            "position_error_p90_m",
            "heading_error_mean_deg",
            "heading_error_p90_deg",
            "update_us",
        ] {
            assert!(scores[key].is_number(), "{filter}.{key}: {scores}");
        }
        assert!(scores["converge_s"].is_number() || scores["converge_s"].is_null());
        assert_eq!(scores["kidnap_recovery_s"].as_array().unwrap().len(), 0, "no kidnap within 6 s");
    }
    let image = image::open(&picture).unwrap().to_rgb8();
    assert!(image.width() >= 1000 && image.pixels().any(|pixel| pixel.0 == [30, 80, 200]), "no PCBL path drawn");
}

#[test]
fn bad_arguments_name_the_problem_and_write_nothing() {
    let directory = tempfile::tempdir().unwrap();
    let report = directory.path().join("report.json");
    let report = report.to_str().unwrap();
    for (arguments, expected) in [
        (vec!["eval", "localization", "--seconds", "-1", "-o", report], "'-1' for '--seconds"),
        (vec!["eval", "localization", "--seconds", "1", "--plot", "paths.svg", "-o", report], "PNG"),
        (vec!["eval", "localization", "--seconds", "1", "--runs", "0", "-o", report], "--runs"),
        (
            vec!["eval", "localization", "--seconds", "1", "--motion-model", "/nonexistent/m.toml", "-o", report],
            "/nonexistent/m.toml",
        ),
        (vec!["fit", "observations", "--frames", "5", "-o", "model.json"], ".toml"),
        (vec!["eval", "localization", "--plot", "/nonexistent/paths.png", "-o", report], "does not exist"),
        (vec!["eval", "localization", "--filter", "pcbl", "--particles", "20", "-o", report], "particle filter only"),
        (vec!["plot", "localization", "-o", "figure.svg"], "PNG"),
    ] {
        let output = cmpack(&arguments);
        assert_eq!(output.status.code(), Some(2), "{arguments:?}: {}", stderr(&output));
        assert!(stderr(&output).contains(expected), "{arguments:?}: {}", stderr(&output));
        assert!(!std::path::Path::new(report).exists());
    }
}

#[test]
fn a_fit_of_too_few_views_says_so_and_the_shipped_model_is_read_as_a_file() {
    let directory = tempfile::tempdir().unwrap();
    let model = directory.path().join("observations.toml");
    let output = cmpack(&["fit", "observations", "--frames", "30", "-o", model.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("render more views (--frames)"), "{}", stderr(&output));
    assert!(!model.exists());
    let shipped =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../config/localization/observations.toml");
    let log = directory.path().join("obs.jsonl");
    std::fs::write(
        &log,
        "{\"t\": 0, \"landmarks\": [{\"name\": \"attacked-left\", \"range\": 1.5, \"bearing\": 0.2}]}\n",
    )
    .unwrap();
    let estimates = directory.path().join("est.jsonl");
    let output = cmpack(&[
        "localize",
        "--input",
        log.to_str().unwrap(),
        "--observation-model",
        shipped.to_str().unwrap(),
        "-o",
        estimates.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert_eq!(std::fs::read_to_string(&estimates).unwrap().lines().count(), 1);
}
