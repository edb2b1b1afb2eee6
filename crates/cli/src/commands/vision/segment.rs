//! `cmpack segment`: the low-level vision of one image, as pictures and a region list.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use cmpack_vision::{ColorSegmenter, Segmentation, SegmenterOptions, YuvImage};
use serde::Serialize;

use super::image_input::{ImageInputArgs, TableArgs};
use super::instruction_set_args::InstructionSetArgs;
use crate::output::{check_output_paths, check_png_paths, say, write_atomically};
use crate::picture::{color_map_to_rgb, png_from_gray, png_from_rgb, side_by_side};
use crate::values::whole_number;

/// Segments an image: colour map, runs, regions per colour (largest first), merged by density.
#[derive(Debug, Args)]
pub struct SegmentArgs {
    /// The image to segment.
    image: PathBuf,
    #[command(flatten)]
    table: TableArgs,
    #[command(flatten)]
    input: ImageInputArgs,
    /// Minimum region area in pixels for every class, instead of the .col file's.
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = whole_number::<u32>(1, u64::from(u32::MAX)))]
    min_area: Option<u32>,
    /// Keep regions as found, without density merging.
    #[arg(long)]
    no_merge: bool,
    #[command(flatten)]
    instruction_set: InstructionSetArgs,
    /// Writes the source (left) beside the classified image (right) as PNG.
    #[arg(long, value_name = "OUT.png")]
    cmap: Option<PathBuf>,
    /// Writes the colour map as an 8-bit greyscale PNG of class indices.
    #[arg(long, value_name = "OUT.png")]
    classes: Option<PathBuf>,
    /// Writes the regions as JSON.
    #[arg(long, value_name = "OUT.json")]
    regions: Option<PathBuf>,
}

/// The `--regions` JSON document.
#[derive(Debug, Serialize)]
struct RegionsDocument {
    width: usize,
    height: usize,
    runs: usize,
    colors: Vec<ColorRegions>,
}

#[derive(Debug, Serialize)]
struct ColorRegions {
    index: u8,
    name: String,
    regions: Vec<RegionRecord>,
}

#[derive(Debug, Serialize)]
struct RegionRecord {
    area: u32,
    x1: u16,
    y1: u16,
    x2: u16,
    y2: u16,
    cx: f64,
    cy: f64,
}

impl SegmentArgs {
    /// Segments the image and writes what was asked for; nothing is written if anything fails.
    pub fn run(self) -> Result<()> {
        check_png_paths(&[(self.cmap.as_deref(), "--cmap"), (self.classes.as_deref(), "--classes")])?;
        check_output_paths(&[
            (self.cmap.as_deref(), "--cmap"),
            (self.classes.as_deref(), "--classes"),
            (self.regions.as_deref(), "--regions"),
        ])?;
        let (table, mut classes) = self.table.read()?;
        if let Some(min_area) = self.min_area {
            classes.set_min_area(min_area);
        }
        let image = self.input.read_image(&self.image)?;
        let options = SegmenterOptions { uv_order: self.input.uv_order.into(), merge_regions: !self.no_merge };
        self.instruction_set.check_environment()?;
        let segmenter = self.instruction_set.apply(ColorSegmenter::new(table, classes, options))?;
        let mut segmentation = Segmentation::new();
        segmenter.segment(&image, &mut segmentation);

        let document = regions_document(&segmenter, &segmentation);
        let mut outputs: Vec<(PathBuf, Vec<u8>)> = Vec::new();
        if let Some(path) = &self.cmap {
            outputs.push((path.clone(), cmap_picture(&image, &segmenter, &segmentation)?));
        }
        if let Some(path) = &self.classes {
            outputs.push((path.clone(), png_from_gray(image.width(), image.height(), segmentation.color_map())?));
        }
        if let Some(path) = &self.regions {
            outputs.push((path.clone(), serde_json::to_vec_pretty(&document)?));
        }
        for (path, bytes) in &outputs {
            write_atomically(path, bytes)?;
        }
        print_summary(&document)?;
        Ok(())
    }
}

fn regions_document(segmenter: &ColorSegmenter, segmentation: &Segmentation) -> RegionsDocument {
    let colors = segmenter
        .classes()
        .iter()
        .enumerate()
        .skip(1)
        .map(|(index, class)| ColorRegions {
            index: index as u8,
            name: class.name.clone(),
            regions: segmentation
                .regions_of(index as u8)
                .map(|region| {
                    let (cx, cy) = region.centroid();
                    RegionRecord {
                        area: region.area,
                        x1: region.x1,
                        y1: region.y1,
                        x2: region.x2,
                        y2: region.y2,
                        cx,
                        cy,
                    }
                })
                .collect(),
        })
        .collect();
    RegionsDocument {
        width: segmentation.width(),
        height: segmentation.height(),
        runs: segmentation.runs().len(),
        colors,
    }
}

/// The source image and its colour map in the classes' display colours, as RGB: the two halves of
/// the report's Figure 1.
pub fn source_and_classified(
    image: &YuvImage,
    segmenter: &ColorSegmenter,
    segmentation: &Segmentation,
) -> [Vec<u8>; 2] {
    [image.to_rgb(), color_map_to_rgb(segmentation.color_map(), segmenter.classes())]
}

fn cmap_picture(image: &YuvImage, segmenter: &ColorSegmenter, segmentation: &Segmentation) -> Result<Vec<u8>> {
    let [source, classified] = source_and_classified(image, segmenter, segmentation);
    let picture = side_by_side(image.width(), &source, &classified);
    png_from_rgb(2 * image.width(), image.height(), &picture)
}

fn print_summary(document: &RegionsDocument) -> anyhow::Result<()> {
    say!("{}x{}: {} runs", document.width, document.height, document.runs);
    for color in &document.colors {
        match color.regions.first() {
            Some(largest) => say!(
                "{:>3} {:<14} {:>4} regions, largest {} px at ({}, {})-({}, {}), centroid ({:.1}, {:.1})",
                color.index,
                color.name,
                color.regions.len(),
                largest.area,
                largest.x1,
                largest.y1,
                largest.x2,
                largest.y2,
                largest.cx,
                largest.cy
            ),
            None => say!("{:>3} {:<14}    0 regions", color.index, color.name),
        }
    }
    Ok(())
}
