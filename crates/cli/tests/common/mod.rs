//! A small scene made here for the command's tests: a 10x6 image in every input format, a
//! threshold table written by the library that classifies it, and its colour classes.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use cmpack_vision::{TableBits, ThresholdTable};
use serde_json::Value;

/// The colour classes: background, orange, blue (min area 1).
pub const COLORS: &str =
    "0 (0 0 0) \"background\" 1 1.0\n1 (255 128 0) \"orange\" 1 0.75\n2 (0 0 255) \"blue\" 1 0.75\n";
/// The YUV value the table calls orange.
pub const ORANGE: [u8; 3] = [200, 100, 200];
/// The YUV value the table calls blue.
pub const BLUE: [u8; 3] = [100, 200, 50];
/// Scene width, pixels.
pub const WIDTH: usize = 10;
/// Scene height, pixels.
pub const HEIGHT: usize = 6;

/// The scene: a 3x2 orange block at (1,1), a 2x2 orange block at (6,0), one blue pixel at (8,4).
pub fn scene_pixel(x: usize, y: usize) -> [u8; 3] {
    if (1..=3).contains(&x) && (1..=2).contains(&y) || (6..=7).contains(&x) && y <= 1 {
        ORANGE
    } else if (x, y) == (8, 4) {
        BLUE
    } else {
        [16, 128, 128]
    }
}

/// A temporary directory holding `t.tm`, `c.col` and the scene as `scene.yuv`, `scene.yuyv`, `scene.png`.
pub struct Fixture {
    directory: tempfile::TempDir,
}

impl Fixture {
    /// Writes the files.
    pub fn new() -> Self {
        let directory = tempfile::tempdir().unwrap();
        let mut table = ThresholdTable::new(TableBits::default());
        for (class, [y, u, v]) in [(1, ORANGE), (2, BLUE)] {
            let cell = table.cell_index(y, u, v);
            table.cells_mut()[cell] = class;
        }
        std::fs::write(directory.path().join("t.tm"), table.to_tm_bytes()).unwrap();
        std::fs::write(directory.path().join("c.col"), COLORS).unwrap();
        let pixels: Vec<[u8; 3]> = (0..WIDTH * HEIGHT).map(|i| scene_pixel(i % WIDTH, i / WIDTH)).collect();
        let planar: Vec<u8> = (0..3).flat_map(|c| pixels.iter().map(move |p| p[c])).collect();
        std::fs::write(directory.path().join("scene.yuv"), planar).unwrap();
        let yuyv: Vec<u8> =
            pixels.chunks(2).flat_map(|pair| [pair[0][0], pair[0][1], pair[1][0], pair[0][2]]).collect();
        std::fs::write(directory.path().join("scene.yuyv"), yuyv).unwrap();
        let interleaved: Vec<u8> = pixels.iter().flatten().copied().collect();
        image::save_buffer(
            directory.path().join("scene.png"),
            &interleaved,
            WIDTH as u32,
            HEIGHT as u32,
            image::ColorType::Rgb8,
        )
        .unwrap();
        Self { directory }
    }

    /// A file in the directory.
    pub fn path(&self, name: &str) -> PathBuf {
        self.directory.path().join(name)
    }

    /// Runs `cmpack` in the directory.
    pub fn run(&self, arguments: &[&str]) -> Output {
        Command::new(env!("CARGO_BIN_EXE_cmpack")).current_dir(self.directory.path()).args(arguments).output().unwrap()
    }
}

/// What a run printed on standard error.
pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// A JSON file, parsed.
pub fn read_json(path: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}
