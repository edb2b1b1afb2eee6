//! `cmpack plot localization` draws the report's Figure 8: four panels with the estimate in green.

use std::process::Command;

#[test]
fn draws_four_panels_with_the_combined_estimate() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("fig8.png");
    let output = Command::new(env!("CARGO_BIN_EXE_cmpack"))
        .args(["plot", "localization", "-o", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(String::from_utf8_lossy(&output.stdout).contains("combined estimate"));
    let picture = image::open(&path).unwrap().to_rgb8();
    assert_eq!(picture.dimensions(), (1200, 1240));
    let green_in_last_panel =
        picture.enumerate_pixels().filter(|(x, y, pixel)| *x >= 600 && *y >= 640 && pixel.0 == [0, 140, 60]).count();
    assert!(green_in_last_panel > 100, "{green_in_last_panel}");
    let green_elsewhere =
        picture.enumerate_pixels().filter(|(x, y, pixel)| (*x < 600 || *y < 640) && pixel.0 == [0, 140, 60]).count();
    assert_eq!(green_elsewhere, 0);
}
