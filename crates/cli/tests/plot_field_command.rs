//! `cmpack plot field` draws a supporter's potential field (the report's Figures 10 and 11) and the
//! descent down it, as PNG or SVG, and refuses bad input with a message naming the option.

use std::path::Path;
use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

fn plot(output: &Path, extra: &[&str]) -> Output {
    let mut arguments = vec!["plot", "field", "-o"];
    arguments.push(output.to_str().unwrap());
    arguments.extend_from_slice(extra);
    cmpack(&arguments)
}

#[test]
fn draws_the_offensive_field_with_its_descent_as_png_and_the_defensive_as_svg() {
    let directory = tempfile::tempdir().unwrap();
    let png = directory.path().join("fig10.png");
    let output = plot(
        &png,
        &[
            "--role",
            "offensive",
            "--ball",
            "0.5,0.6",
            "--attacker",
            "0.35,0.6",
            "--teammate",
            "-2.05,0.1",
            "--from",
            "-1.5,1.0",
        ],
    );
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let printed = String::from_utf8_lossy(&output.stdout);
    assert!(printed.contains("descent from (-1.500, 1.000)") && printed.contains("a local minimum"), "{printed}");
    let picture = image::open(&png).unwrap().to_rgb8();
    assert_eq!(picture.dimensions(), (1280, 740));
    // The descent's white path is drawn, and the carpet is shaded in more than a few colours.
    assert!(picture.pixels().filter(|pixel| pixel.0 == [255, 255, 255]).count() > 1000);
    let mut colours: Vec<[u8; 3]> = picture.pixels().map(|pixel| pixel.0).collect();
    colours.sort_unstable();
    colours.dedup();
    assert!(colours.len() > 12, "{} colours", colours.len());

    let svg = directory.path().join("fig11.svg");
    let output = plot(&svg, &["--role", "defensive", "--ball", "0.5,0.6", "--attacker", "0.35,0.6"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("Defensive supporter"), "{}", &text[..200.min(text.len())]);
}

#[test]
fn refuses_bad_input_naming_the_option_and_writes_nothing() {
    let directory = tempfile::tempdir().unwrap();
    let png = directory.path().join("fig.png");
    let bad_parameters = directory.path().join("bad.toml");
    std::fs::write(&bad_parameters, "[ball]\nequilibrium = -0.8\n").unwrap();
    let bad_parameters = bad_parameters.to_str().unwrap();
    let gif = directory.path().join("fig.gif");
    let cases: [(&Path, Vec<&str>, &str); 7] = [
        (&png, vec!["--role", "goalie", "--ball", "0,0"], "--role"),
        (&png, vec!["--role", "offensive", "--ball", "3,0"], "--ball 3,0"),
        (&png, vec!["--role", "offensive", "--ball", "0,0", "--teammate", "0,9"], "--teammate 0,9"),
        (&png, vec!["--role", "defensive", "--ball", "0,0", "--from", "2.5,0"], "--from 2.5,0"),
        (&png, vec!["--role", "defensive", "--ball", "0,0", "--params", bad_parameters], "ball.equilibrium"),
        (&png, vec!["--role", "defensive", "--ball", "0,0", "--attacker", "x,1"], "--attacker"),
        (&gif, vec!["--role", "defensive", "--ball", "0,0"], "-o "),
    ];
    for (output, extra, named) in cases {
        let result = plot(output, &extra);
        let message = String::from_utf8_lossy(&result.stderr);
        assert_eq!(result.status.code(), Some(2), "{extra:?}: {message}");
        assert!(message.contains(named), "{extra:?}: {message}");
        assert!(!output.exists(), "{extra:?} wrote {}", output.display());
    }
}
