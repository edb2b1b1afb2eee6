//! `--instruction-set`, shared by the commands that run the low-level vision (`segment`,
//! `bench vision`): which kernels it runs, so that each can be timed and checked on one machine.

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use cmpack_vision::{ColorSegmenter, INSTRUCTION_SET_VARIABLE, InstructionSet};

/// The instruction set option.
#[derive(Debug, Args)]
pub struct InstructionSetArgs {
    /// Instruction set of the low-level vision [default: $CMPACK_INSTRUCTION_SET, else the best this
    /// processor has]; one it lacks is an error.
    #[arg(long, value_enum, value_name = "SET")]
    pub instruction_set: Option<InstructionSetArg>,
}

/// An instruction set as the command line names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InstructionSetArg {
    /// No intrinsics (baseline x86-64 on x86).
    Portable,
    /// AVX2, BMI1, BMI2, LZCNT and POPCNT.
    Avx2,
    /// AVX-512 F, BW, VBMI, VBMI2 and VPOPCNTDQ with the AVX2 set.
    Avx512,
}

impl From<InstructionSetArg> for InstructionSet {
    fn from(arg: InstructionSetArg) -> Self {
        match arg {
            InstructionSetArg::Portable => InstructionSet::Portable,
            InstructionSetArg::Avx2 => InstructionSet::Avx2,
            InstructionSetArg::Avx512 => InstructionSet::Avx512,
        }
    }
}

impl InstructionSetArgs {
    /// Checks the environment variable, which every segmenter reads when it is made (a bad one is
    /// an error here rather than a panic there); call before making one.
    pub fn check_environment(&self) -> Result<()> {
        InstructionSet::from_environment()?;
        Ok(())
    }

    /// `segmenter` running the chosen set: the option's, else the environment variable's, else the
    /// best this processor has. A set it lacks, or a bad variable, is an error.
    pub fn apply(&self, segmenter: ColorSegmenter) -> Result<ColorSegmenter> {
        let chosen = match self.instruction_set {
            Some(arg) => InstructionSet::from(arg),
            None => InstructionSet::from_environment()?.unwrap_or_else(InstructionSet::best_available),
        };
        segmenter.with_instruction_set(chosen).with_context(|| {
            let source = if self.instruction_set.is_some() { "--instruction-set" } else { INSTRUCTION_SET_VARIABLE };
            format!("{source} {chosen}")
        })
    }
}
