//! `cmpack learn`: a threshold table learned from images and their label images.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use cmpack_vision::{
    ColorClasses, DEFAULT_CONFIDENCE, DEFAULT_FALLOFF, TableBits, ThresholdLearner, ThresholdTable, YuvImage,
};

use super::image_input::ImageInputArgs;
use crate::output::{say, write_atomically};
use crate::progress::{counting_bar, spinner};
use crate::values::number_within;

/// Learns a threshold table from labelled images (labels: 8-bit PNGs of class indices, 0 = background).
#[derive(Debug, Args)]
pub struct LearnArgs {
    /// Training images: files, or directories whose images are taken in name order.
    #[arg(long, required = true, num_args = 1.., value_name = "DIR_OR_FILES")]
    images: Vec<PathBuf>,
    /// Label images, one per training image and paired with them in order: files, or directories of PNGs.
    #[arg(long, required = true, num_args = 1.., value_name = "DIR_OR_FILES")]
    labels: Vec<PathBuf>,
    /// CMVision colour classes (.col) the labels index.
    #[arg(long, value_name = "C.col")]
    colors: PathBuf,
    #[command(flatten)]
    input: ImageInputArgs,
    /// Table bits of Y, U and V.
    #[arg(long, value_name = "Y,U,V", default_value = "4,6,6", value_parser = parse_bits)]
    bits: TableBits,
    /// Weight ratio per cell of Manhattan distance, between 0 and 1.
    #[arg(long, value_name = "F", default_value_t = DEFAULT_FALLOFF, allow_hyphen_values = true, value_parser = number_within(0.0, 1.0))]
    falloff: f64,
    /// The share of a cell's weight a class needs to win it (default 0.5), e.g. `orange=0.6`; repeatable.
    #[arg(long, value_name = "NAME=VALUE", value_parser = parse_confidence)]
    confidence: Vec<(String, f64)>,
    /// The learned table (written in `YUV'8` order).
    #[arg(short = 'o', value_name = "OUT.tm")]
    output: PathBuf,
}

impl LearnArgs {
    /// Learns the table, reports what it used and how well it fits, and writes it.
    pub fn run(self) -> Result<()> {
        let classes = ColorClasses::read_col(&self.colors)?;
        let mut confidence = vec![DEFAULT_CONFIDENCE; classes.len()];
        for (name, value) in &self.confidence {
            let index = classes.index_of(name).with_context(|| {
                format!("--confidence {name}={value}: {} has no class `{name}`", self.colors.display())
            })?;
            confidence[index as usize] = *value;
        }
        let image_paths = expand(&self.images, is_image_file)?;
        let label_paths = expand(&self.labels, |path| has_extension(path, &["png"]))?;
        if image_paths.len() != label_paths.len() {
            bail!(
                "{} training images but {} label images: they are paired in order",
                image_paths.len(),
                label_paths.len()
            );
        }
        let uv_order = self.input.uv_order.into();
        let mut learner = ThresholdLearner::new(self.bits, classes.len(), uv_order)?;
        let mut training = Vec::with_capacity(image_paths.len());
        let progress = counting_bar(image_paths.len() as u64, "images")?;
        for (image_path, label_path) in progress.wrap_iter(image_paths.iter().zip(&label_paths)) {
            let image = self.input.read_image(image_path)?;
            let labels = read_labels(label_path, &image)?;
            learner.add_image(&image, &labels).with_context(|| format!("{}", label_path.display()))?;
            training.push((image, labels));
        }
        progress.finish_and_clear();
        let learning = spinner("spreading the labels over the table")?;
        let table = learner.learn(self.falloff, &confidence)?;
        learning.finish_and_clear();
        let accuracy = training_accuracy(&table, uv_order, &training);
        write_atomically(&self.output, &table.to_tm_bytes())?;
        say!("{} labelled images", training.len());
        for (class, count) in classes.iter().zip(learner.pixels_per_class()) {
            say!("{:<16} {count:>10} pixels", class.name);
        }
        say!("training_accuracy: {:.4}", accuracy);
        Ok(())
    }
}

/// The fraction of training pixels the learned table classifies as labelled.
fn training_accuracy(
    table: &ThresholdTable,
    uv_order: cmpack_vision::UvOrder,
    training: &[(YuvImage, Vec<u8>)],
) -> f64 {
    let (mut right, mut total) = (0usize, 0usize);
    for (image, labels) in training {
        let mut classes = vec![0; labels.len()];
        cmpack_vision::classify(image, table, uv_order, &mut classes);
        right += classes.iter().zip(labels).filter(|(a, b)| a == b).count();
        total += labels.len();
    }
    right as f64 / total.max(1) as f64
}

/// A label PNG as class indices, checked against its image's size.
fn read_labels(path: &Path, image: &YuvImage) -> Result<Vec<u8>> {
    let labels = image::open(path).with_context(|| format!("{}: cannot read the label image", path.display()))?;
    let labels = labels.to_luma8();
    let (width, height) = (labels.width() as usize, labels.height() as usize);
    if (width, height) != (image.width(), image.height()) {
        bail!("{}: labels are {width}x{height}, its image is {}x{}", path.display(), image.width(), image.height());
    }
    Ok(labels.into_raw())
}

fn has_extension(path: &Path, extensions: &[&str]) -> bool {
    path.extension().and_then(|e| e.to_str()).is_some_and(|e| extensions.contains(&e.to_ascii_lowercase().as_str()))
}

fn is_image_file(path: &Path) -> bool {
    has_extension(path, &["png", "jpg", "jpeg", "yuv", "yuyv"])
}

/// Files as given, directories replaced by their files that `keep` accepts, in name order.
fn expand(paths: &[PathBuf], keep: fn(&Path) -> bool) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            let entries = std::fs::read_dir(path).with_context(|| format!("{}: cannot list", path.display()))?;
            let mut found: Vec<PathBuf> = entries
                .filter_map(|entry| entry.ok().map(|entry| entry.path()))
                .filter(|file| file.is_file() && keep(file))
                .collect();
            found.sort();
            if found.is_empty() {
                bail!("{}: no usable files in this directory", path.display());
            }
            files.extend(found);
        } else {
            files.push(path.clone());
        }
    }
    Ok(files)
}

/// Parses `Y,U,V` table bits, e.g. `4,6,6`.
fn parse_bits(text: &str) -> Result<TableBits> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let [y, u, v] = parts[..] else { bail!("expected three bit counts like 4,6,6, found `{text}`") };
    let number = |part: &str| part.parse::<u8>().with_context(|| format!("`{part}` in `{text}` is not a bit count"));
    TableBits::new(number(y)?, number(u)?, number(v)?).map_err(anyhow::Error::msg)
}

/// Parses `NAME=VALUE` with a value in 0..=1.
fn parse_confidence(text: &str) -> Result<(String, f64)> {
    let (name, value) = text.split_once('=').with_context(|| format!("expected NAME=VALUE, found `{text}`"))?;
    let value: f64 = value.trim().parse().with_context(|| format!("`{value}` in `{text}` is not a number"))?;
    if !(0.0..=1.0).contains(&value) {
        bail!("confidence {value} in `{text}` is outside 0..1");
    }
    Ok((name.trim().to_owned(), value))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bits_and_confidences_parse_and_bad_ones_say_why() {
        assert_eq!(parse_bits("5, 6,7").unwrap(), TableBits::new(5, 6, 7).unwrap());
        assert!(parse_bits("4,6").unwrap_err().to_string().contains("three bit counts"));
        assert!(parse_bits("4,6,9").unwrap_err().to_string().contains("1..=8"));
        assert_eq!(parse_confidence("orange=0.6").unwrap(), ("orange".to_owned(), 0.6));
        assert!(parse_confidence("orange").is_err());
        assert!(parse_confidence("orange=2").unwrap_err().to_string().contains("outside"));
    }
}
