//! `cmpack bench vision`: times the whole low-level pipeline (table lookup to merged, sorted
//! regions) on the given frames, in process and single-threaded, and reports each stage's mean
//! and each frame's least time (the figure this noisy kind of machine disturbs least).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::Result;
use clap::Args;
use cmpack_vision::{ColorSegmenter, Segmentation, SegmenterOptions, Stage};

use crate::commands::vision::image_input::{ImageInputArgs, TableArgs};
use crate::commands::vision::instruction_set_args::InstructionSetArgs;
use crate::output::say;
use crate::values::whole_number;

/// Times the low-level vision per frame.
#[derive(Debug, Args)]
pub struct BenchVisionArgs {
    /// Frames to segment, each in turn.
    #[arg(required = true)]
    images: Vec<PathBuf>,
    #[command(flatten)]
    table: TableArgs,
    #[command(flatten)]
    input: ImageInputArgs,
    /// Passes over all frames (after one warm-up pass).
    #[arg(long, default_value_t = 2000, allow_hyphen_values = true, value_parser = whole_number::<u32>(1, u64::from(u32::MAX)))]
    iterations: u32,
    #[command(flatten)]
    instruction_set: InstructionSetArgs,
}

impl BenchVisionArgs {
    /// Runs the timing and prints microseconds per frame for each stage, then the least time of
    /// one segmentation of each frame, then `frames_per_second`.
    pub fn run(self) -> Result<()> {
        let (table, classes) = self.table.read()?;
        let frames = self.input.read_images(&self.images)?;
        let options = SegmenterOptions { uv_order: self.input.uv_order.into(), ..SegmenterOptions::default() };
        self.instruction_set.check_environment()?;
        let segmenter = self.instruction_set.apply(ColorSegmenter::new(table, classes, options))?;
        let mut segmentation = Segmentation::new();
        for frame in &frames {
            segmenter.segment(frame, &mut segmentation);
        }

        let mut stage_totals = [Duration::ZERO; Stage::ALL.len()];
        let mut least_of_frame = vec![Duration::MAX; frames.len()];
        for _ in 0..self.iterations {
            for (frame, least) in frames.iter().zip(&mut least_of_frame) {
                let frame_start = Instant::now();
                let mut stage_start = frame_start;
                segmenter.segment_observed(frame, &mut segmentation, |stage| {
                    let now = Instant::now();
                    stage_totals[stage as usize] += now - stage_start;
                    stage_start = now;
                });
                *least = (*least).min(stage_start - frame_start);
            }
        }

        let frame_count = f64::from(self.iterations) * frames.len() as f64;
        let microseconds_per_frame = |total: Duration| total.as_secs_f64() * 1e6 / frame_count;
        say!(
            "{} frames x {} iterations, instruction set {}",
            frames.len(),
            self.iterations,
            segmenter.instruction_set()
        );
        for (stage, total) in Stage::ALL.iter().zip(stage_totals) {
            say!("{:<20} {:>9.2} us/frame", stage.name(), microseconds_per_frame(total));
        }
        let whole: Duration = stage_totals.iter().sum();
        say!("{:<20} {:>9.2} us/frame", "total", microseconds_per_frame(whole));
        for (path, least) in self.images.iter().zip(least_of_frame) {
            let name =
                path.file_name().map_or_else(|| path.display().to_string(), |name| name.to_string_lossy().into());
            say!("least {name:<20} {:>9.2} us", least.as_secs_f64() * 1e6);
        }
        say!("frames_per_second: {:.0}", frame_count / whole.as_secs_f64());
        Ok(())
    }
}
