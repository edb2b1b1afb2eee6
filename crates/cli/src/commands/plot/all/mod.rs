//! `cmpack plot all`: the gallery of the CMPack'02 report's figures, each drawn by the live code
//! with the default inputs of the command that draws it alone, and an `index.html` showing them.

mod camera_figures;
mod page;

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use cmpack_behavior::potential_fields::SupporterRole;

use super::field::SupporterScene;
use super::gait;
use super::localization::ConstraintsFigure;
use super::radial;
use crate::output::{say, write_atomically};
use crate::progress::counting_bar;

/// Draws every figure of the report the code can make, and a page showing them.
#[derive(Debug, Args)]
pub struct AllPlotArgs {
    /// The folder the PNGs and `index.html` are written to; made if missing.
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    output: PathBuf,
}

/// One figure of the gallery: its file, what the page says about it, and how it is drawn.
pub struct GalleryFigure {
    /// The PNG's name in the folder.
    pub file: &'static str,
    /// Which of the report's figures it is, e.g. "Figure 1".
    pub report_figure: &'static str,
    /// Its title.
    pub title: &'static str,
    /// A line saying what it shows.
    pub shows: &'static str,
    /// The commands that draw it alone.
    pub alone: &'static str,
    /// How what they draw differs from the gallery's figure, if it does.
    pub alone_differs: Option<&'static str>,
    /// Draws it, as PNG bytes.
    pub make: fn() -> Result<Vec<u8>>,
}

/// The report's figures the gallery draws, in the report's order.
pub const FIGURES: [GalleryFigure; 7] = [
    GalleryFigure {
        file: "fig01-segmentation.png",
        report_figure: "Figure 1",
        title: "Colour segmentation",
        shows: "a camera frame rendered by the simulator (the goalie's view down the field) beside the colour \
                class the shipped threshold table gives each of its pixels, as CMVision's low-level vision does",
        alone: "cmpack render --pose -1.95,0.1,0 --ball 0.4,-0.2 --robot red:-0.6,0.5,-20deg \
                --robot red:0.9,-0.3,160deg --robot blue:0.2,0.2,10deg --robot blue:1.6,0.6,200deg --seed 1 \
                -o view.png --yuv view.yuv && cmpack segment view.yuv --size 176x144 \
                --thresholds config/vision/rendered.tm --colors config/vision/rendered.col --cmap fig1.png",
        alone_differs: Some(
            "run in the repository, whose config/vision/ holds the table files; the two pictures alone, without the title, axes and key",
        ),
        make: camera_figures::segmentation_png,
    },
    GalleryFigure {
        file: "fig06-sonar-scan-lines.png",
        report_figure: "Figure 6",
        title: "Radial scan lines of the visual sonar",
        shows: "the visual sonar's scan lines projected on a rendered frame, the clear field found along each, \
                and the objects where they meet the carpet, coloured by kind",
        alone: "cmpack render --pose 0,0,0 --head -0.3,0,0 --ball 0.5,0.12 --robot red:0.95,-0.3,90deg \
                --robot blue:1.4,0.45,3.0 --seed 5 -o view.png --yuv view.yuv && cmpack sonar view.yuv \
                --size 176x144 --head -0.3,0,0 --thresholds config/vision/rendered.tm \
                --colors config/vision/rendered.col --draw fig6.png",
        alone_differs: Some(
            "run in the repository, whose config/vision/ holds the table files; the drawing alone, without the title, axes and key",
        ),
        make: camera_figures::sonar_png,
    },
    GalleryFigure {
        file: "fig07-radial-model.png",
        report_figure: "Figure 7",
        title: "A radial model built walking between two white walls",
        shows: "the radial model of a robot that walked 6 s between two walls with its head scanning, every frame \
                rendered and run through the visual sonar, seen from above with the robot facing up",
        alone: "cmpack plot radial -o fig7.png",
        alone_differs: Some("the model alone, without the title, axes and key"),
        make: radial::default_figure_png,
    },
    GalleryFigure {
        file: "fig08-localization-constraints.png",
        report_figure: "Figure 8",
        title: "The constraints of a range and a bearing in PCBL",
        shows: "the report's four panels from PCBL's own code: a range to one landmark and a bearing to another, \
                the circle and the line they put the robot on, the Gaussians PCBL fits where they come nearest \
                its prior, and the prior and both combined into the estimate",
        alone: "cmpack plot localization -o fig8.png",
        alone_differs: None,
        make: || ConstraintsFigure::new()?.png(),
    },
    GalleryFigure {
        file: "fig10-offensive-supporter.png",
        report_figure: "Figure 10",
        title: "The offensive supporter's potential field",
        shows: "the contour plot of the offensive supporter's potential (darker is lower) with the ball, the \
                primary attacker, the goalie, and the descent from a start to the local minimum it reaches (the \
                report gives no positions for its scene; this is the README's); the attacked goal is on the \
                right here, where the report's figure has it on the left",
        alone: "cmpack plot field --role offensive --ball 0.5,0.6 --attacker 0.35,0.6 --teammate -2.05,0.1 \
                --from -1.5,1.0 -o fig10.png",
        alone_differs: None,
        make: || SupporterScene::report_example(SupporterRole::Offensive).png(),
    },
    GalleryFigure {
        file: "fig11-defensive-supporter.png",
        report_figure: "Figure 11",
        title: "The defensive supporter's potential field",
        shows: "the same scene under the defensive supporter's potential, and its descent; the attacked goal is \
                on the right here, where the report's figure has it on the left",
        alone: "cmpack plot field --role defensive --ball 0.5,0.6 --attacker 0.35,0.6 --teammate -2.05,0.1 \
                --from 1.5,-1.0 -o fig11.png",
        alone_differs: None,
        make: || SupporterScene::report_example(SupporterRole::Defensive).png(),
    },
    GalleryFigure {
        file: "fig12-gait-timing.png",
        report_figure: "Figure 12",
        title: "Gait timing",
        shows: "when each paw is in the air over two cycles of the shipped trot, and the paws' paths seen from \
                the side walking at 0.2 m/s; the report's figure compares several gaits, which --params crawl, \
                pace or large_rotation draws one at a time",
        alone: "cmpack plot gait -o fig12.png",
        alone_differs: None,
        make: gait::default_png,
    },
];

impl AllPlotArgs {
    /// Draws every figure in memory, then writes them and the page; nothing is written if a figure fails.
    pub fn run(self) -> Result<()> {
        check_output_folder(&self.output)?;
        let progress = counting_bar(FIGURES.len() as u64, "figures")?;
        let mut drawn = Vec::with_capacity(FIGURES.len());
        for figure in &FIGURES {
            progress.set_message(format!("{}: {}", figure.report_figure, figure.title));
            let bytes =
                (figure.make)().with_context(|| format!("drawing {} ({})", figure.report_figure, figure.file))?;
            drawn.push((figure.file, bytes));
            progress.inc(1);
        }
        progress.finish_and_clear();
        std::fs::create_dir_all(&self.output)
            .with_context(|| format!("-o {}: cannot make the folder", self.output.display()))?;
        for (file, bytes) in &drawn {
            write_atomically(&self.output.join(file), bytes)?;
        }
        let index = self.output.join("index.html");
        write_atomically(&index, page::index_html(&FIGURES).as_bytes())?;
        for (file, _) in &drawn {
            say!("figure: {}", self.output.join(file).display());
        }
        say!("page: {}", index.display());
        Ok(())
    }
}

/// Checks before any work that `folder` is a folder or can be made: neither it nor the nearest of
/// its parents that exists is a file.
fn check_output_folder(folder: &Path) -> Result<()> {
    let nearest_existing = folder.ancestors().find(|path| !path.as_os_str().is_empty() && path.exists());
    match nearest_existing {
        Some(path) if !path.is_dir() && path == folder => {
            bail!("-o {}: is a file, not a folder; give a folder for the figures and index.html", folder.display())
        }
        Some(path) if !path.is_dir() => {
            bail!("-o {}: cannot make the folder: {} is a file", folder.display(), path.display())
        }
        _ => Ok(()),
    }
}
