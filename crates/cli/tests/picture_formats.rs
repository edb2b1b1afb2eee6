//! Every option that writes a picture writes the format its file name says or refuses the name,
//! before any work, naming the option and the extensions it takes: no PNG bytes under `.bmp`.

use std::process::Command;

#[test]
fn a_picture_name_in_a_format_not_written_is_refused_before_any_work() {
    let directory = tempfile::tempdir().unwrap();
    let png_only = "the picture is written as PNG; give a name ending in .png";
    let png_or_svg = "the picture is written as PNG or SVG; give a name ending in .png or .svg";
    let cases: &[(&[&str], &str, &str)] = &[
        (&["render", "--pose", "0,0,0", "-o", "out.bmp"], "--output out.bmp", png_only),
        (&["render", "--pose", "0,0,0", "-o", "view.png", "--labels", "labels.jpg"], "--labels labels.jpg", png_only),
        (
            &["segment", "f.yuv", "--thresholds", "t.tm", "--colors", "c.col", "--cmap", "c.jpg"],
            "--cmap c.jpg",
            png_only,
        ),
        (
            &["segment", "f.yuv", "--thresholds", "t.tm", "--colors", "c.col", "--classes", "k.gif"],
            "--classes k.gif",
            png_only,
        ),
        (
            &["sonar", "f.yuv", "--thresholds", "t.tm", "--colors", "c.col", "--head", "0,0,0", "--draw", "d.svg"],
            "--draw d.svg",
            png_only,
        ),
        (&["see", "f.yuv", "--head", "0,0,0", "--draw", "d.jpeg"], "--draw d.jpeg", png_only),
        (&["plot", "radial", "-o", "r.svg"], "-o r.svg", png_only),
        (&["plot", "localization", "-o", "l.svg"], "-o l.svg", png_only),
        (&["plot", "field", "--role", "offensive", "--ball", "0,0", "-o", "f.bmp"], "-o f.bmp", png_or_svg),
        (&["plot", "gait", "-o", "g.pdf"], "-o g.pdf", png_or_svg),
        (&["eval", "localization", "--plot", "p.tiff"], "--plot p.tiff", png_only),
    ];
    for &(arguments, named, expected) in cases {
        let output =
            Command::new(env!("CARGO_BIN_EXE_cmpack")).current_dir(directory.path()).args(arguments).output().unwrap();
        let message = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{arguments:?}: {message}");
        assert!(message.contains(&format!("{named}: {expected}")), "{arguments:?}: {message}");
        assert_eq!(std::fs::read_dir(directory.path()).unwrap().count(), 0, "{arguments:?} wrote something");
    }
}
