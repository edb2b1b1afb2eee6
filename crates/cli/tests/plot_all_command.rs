//! `cmpack plot all` end to end: the gallery's folder holds exactly the PNGs its index.html shows,
//! each a real picture; an output that is an existing file exits with code 2 and writes nothing.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::{Command, Output};

fn cmpack(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cmpack")).args(arguments).output().unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// The files the page's `<img src="...">` name.
fn images_on_page(page: &str) -> Vec<String> {
    page.split("<img src=\"").skip(1).filter_map(|rest| rest.split('"').next()).map(str::to_owned).collect()
}

fn files_in(folder: &Path) -> BTreeSet<String> {
    std::fs::read_dir(folder).unwrap().map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned()).collect()
}

#[test]
fn the_gallery_writes_every_figure_its_page_shows() {
    let directory = tempfile::tempdir().unwrap();
    let gallery = directory.path().join("new").join("gallery");
    let output = cmpack(&["plot", "all", "-o", gallery.to_str().unwrap()]);
    assert!(output.status.success(), "{}", stderr(&output));
    let page = std::fs::read_to_string(gallery.join("index.html")).unwrap();
    let shown = images_on_page(&page);
    assert_eq!(shown.len(), 7, "{shown:?}");
    for figure in ["Figure 1:", "Figure 6:", "Figure 7:", "Figure 8:", "Figure 10:", "Figure 11:", "Figure 12:"] {
        assert!(page.contains(figure), "the page has no {figure}");
    }
    assert_eq!(page.matches("Alone: <code>cmpack ").count(), 7, "a figure has no command of its own");
    let mut expected: BTreeSet<String> = shown.iter().cloned().collect();
    assert_eq!(expected.len(), shown.len(), "a figure is shown twice: {shown:?}");
    expected.insert("index.html".to_owned());
    assert_eq!(files_in(&gallery), expected);
    for file in &shown {
        let picture = image::open(gallery.join(file)).unwrap_or_else(|error| panic!("{file}: {error}")).to_rgb8();
        let (width, height) = picture.dimensions();
        assert!((600..=2000).contains(&width) && (500..=2000).contains(&height), "{file}: {width}x{height}");
        let first = picture.get_pixel(0, 0);
        let differing = picture.pixels().filter(|pixel| *pixel != first).count();
        assert!(differing > (width * height / 20) as usize, "{file}: only {differing} pixels differ from the corner");
        // The title is drawn in dark text across the top.
        let dark_in_title = (0..width)
            .flat_map(|x| (0..30).map(move |y| (x, y)))
            .filter(|&(x, y)| picture.get_pixel(x, y).0.iter().all(|&channel| channel < 100))
            .count();
        assert!(dark_in_title > 200, "{file}: no title ({dark_in_title} dark pixels at the top)");
    }
    let printed = String::from_utf8_lossy(&output.stdout);
    assert!(printed.contains("index.html"), "{printed}");
}

#[test]
fn an_output_that_is_a_file_exits_2_and_writes_nothing() {
    let directory = tempfile::tempdir().unwrap();
    let file = directory.path().join("gallery");
    std::fs::write(&file, "kept").unwrap();
    let output = cmpack(&["plot", "all", "-o", file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    assert!(message.contains("-o ") && message.contains("is a file, not a folder"), "{message}");
    let inside = file.join("figures");
    let output = cmpack(&["plot", "all", "-o", inside.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("is a file"), "{}", stderr(&output));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "kept");
    assert_eq!(files_in(directory.path()), BTreeSet::from(["gallery".to_owned()]));
}
