//! The one place that decides which instruction set the low-level vision runs with: the best the
//! processor has, detected once per process, unless forced by the caller
//! ([`crate::ColorSegmenter::with_instruction_set`]) or, for tests and benches, by the
//! [`INSTRUCTION_SET_VARIABLE`] environment variable. Forcing a set the processor lacks is an
//! error, never a kernel run without its instructions.

use std::fmt;
use std::str::FromStr;
use std::sync::OnceLock;

#[cfg(target_arch = "x86_64")]
use crate::low_level::x86::tokens::{Avx2Token, Avx512Token, missing_avx2_features, missing_avx512_features};

/// The environment variable that forces an instruction set (`portable`, `avx2` or `avx512`) on
/// every segmenter and free function of the process that is not given one.
pub const INSTRUCTION_SET_VARIABLE: &str = "CMPACK_INSTRUCTION_SET";

/// A level of machine-specific code. Every level gives the same colour maps, runs and regions;
/// only the time differs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum InstructionSet {
    /// No intrinsics: what the compiler makes for the target's baseline (on x86-64, SSE2).
    Portable,
    /// x86-64 with AVX2, BMI1, BMI2, LZCNT and POPCNT (Intel since Haswell, AMD since Zen).
    Avx2,
    /// The AVX2 level with AVX-512 F, BW, VBMI, VBMI2 and VPOPCNTDQ (Intel since Ice Lake, AMD
    /// since Zen 4).
    Avx512,
}

/// Why an instruction set cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum InstructionSetError {
    /// The name is none of `portable`, `avx2` and `avx512`.
    #[error("unknown instruction set {0:?} (expected portable, avx2 or avx512)")]
    Unknown(String),
    /// The processor lacks features the set needs.
    #[error("this processor cannot run the {set} instruction set: it lacks {missing}")]
    Unavailable {
        /// The set asked for.
        set: InstructionSet,
        /// The missing features, comma-separated (or the architecture, off x86-64).
        missing: String,
    },
    /// The environment variable holds a set that cannot be used.
    #[error("{INSTRUCTION_SET_VARIABLE}: {0}")]
    Environment(Box<InstructionSetError>),
}

impl InstructionSet {
    /// Every level, the portable one first.
    pub const ALL: [InstructionSet; 3] = [InstructionSet::Portable, InstructionSet::Avx2, InstructionSet::Avx512];

    /// The name used on the command line and in [`INSTRUCTION_SET_VARIABLE`].
    pub fn name(self) -> &'static str {
        match self {
            InstructionSet::Portable => "portable",
            InstructionSet::Avx2 => "avx2",
            InstructionSet::Avx512 => "avx512",
        }
    }

    /// Whether this processor can run the level.
    pub fn is_available(self) -> bool {
        self.check().is_ok()
    }

    /// The best level this processor runs (detected once).
    pub fn best_available() -> InstructionSet {
        static BEST: OnceLock<InstructionSet> = OnceLock::new();
        *BEST.get_or_init(|| {
            InstructionSet::ALL.into_iter().rev().find(|set| set.is_available()).unwrap_or(InstructionSet::Portable)
        })
    }

    /// The level [`INSTRUCTION_SET_VARIABLE`] forces, if it is set (and not empty).
    pub fn from_environment() -> Result<Option<InstructionSet>, InstructionSetError> {
        let Some(value) = std::env::var_os(INSTRUCTION_SET_VARIABLE) else { return Ok(None) };
        let value = value.to_string_lossy();
        if value.trim().is_empty() {
            return Ok(None);
        }
        let set: InstructionSet = value.parse().map_err(|error| InstructionSetError::Environment(Box::new(error)))?;
        set.check().map_err(|error| InstructionSetError::Environment(Box::new(error)))?;
        Ok(Some(set))
    }

    /// The level used where none is given: [`INSTRUCTION_SET_VARIABLE`]'s, else the best
    /// available (decided once per process).
    ///
    /// # Panics
    /// If the variable names an unknown level or one this processor lacks; read it with
    /// [`InstructionSet::from_environment`] first to report that as an error instead.
    pub fn process_default() -> InstructionSet {
        static DEFAULT: OnceLock<InstructionSet> = OnceLock::new();
        *DEFAULT.get_or_init(|| match InstructionSet::from_environment() {
            Ok(forced) => forced.unwrap_or_else(InstructionSet::best_available),
            Err(error) => panic!("{error}"),
        })
    }

    /// Ok where this processor can run the level, else what it lacks.
    pub fn check(self) -> Result<(), InstructionSetError> {
        self.kernels().map(|_| ())
    }

    /// The dispatch of the level, holding the proof of its instructions.
    pub(crate) fn kernels(self) -> Result<Kernels, InstructionSetError> {
        let unavailable = |missing: String| InstructionSetError::Unavailable { set: self, missing };
        match self {
            InstructionSet::Portable => Ok(Kernels::Portable),
            #[cfg(target_arch = "x86_64")]
            InstructionSet::Avx2 => {
                Avx2Token::detect().map(Kernels::Avx2).ok_or_else(|| unavailable(missing_avx2_features().join(", ")))
            }
            #[cfg(target_arch = "x86_64")]
            InstructionSet::Avx512 => Avx512Token::detect().map(Kernels::Avx512).ok_or_else(|| {
                let mut missing = missing_avx2_features();
                missing.extend(missing_avx512_features());
                unavailable(missing.join(", "))
            }),
            #[cfg(not(target_arch = "x86_64"))]
            InstructionSet::Avx2 | InstructionSet::Avx512 => {
                Err(unavailable(format!("x86-64 (this is {})", std::env::consts::ARCH)))
            }
        }
    }
}

impl fmt::Display for InstructionSet {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(self.name())
    }
}

impl FromStr for InstructionSet {
    type Err = InstructionSetError;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        let name = name.trim();
        InstructionSet::ALL
            .into_iter()
            .find(|set| set.name().eq_ignore_ascii_case(name))
            .ok_or_else(|| InstructionSetError::Unknown(name.to_owned()))
    }
}

/// What the stages dispatch on: a level, with its token where it has one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kernels {
    /// No intrinsics.
    Portable,
    /// The AVX2 kernels.
    #[cfg(target_arch = "x86_64")]
    Avx2(Avx2Token),
    /// The AVX-512 kernels.
    #[cfg(target_arch = "x86_64")]
    Avx512(Avx512Token),
}

impl Kernels {
    /// The kernels of [`InstructionSet::process_default`].
    pub(crate) fn process_default() -> Kernels {
        InstructionSet::process_default().kernels().expect("the process default was checked")
    }

    /// The level these kernels are.
    pub(crate) fn instruction_set(self) -> InstructionSet {
        match self {
            Kernels::Portable => InstructionSet::Portable,
            #[cfg(target_arch = "x86_64")]
            Kernels::Avx2(_) => InstructionSet::Avx2,
            #[cfg(target_arch = "x86_64")]
            Kernels::Avx512(_) => InstructionSet::Avx512,
        }
    }
}

/// The kernels of every level this processor runs, the portable ones first, after saying on
/// standard error which levels `test` could not run here (for the tests that compare the levels).
#[cfg(test)]
pub(crate) fn each_available_kernels(test: &str) -> Vec<Kernels> {
    let mut available = Vec::new();
    for set in InstructionSet::ALL {
        match set.kernels() {
            Ok(kernels) => available.push(kernels),
            Err(error) => eprintln!("{test}: skipped the {set} path ({error})"),
        }
    }
    available
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back_and_unknown_names_are_errors() {
        for set in InstructionSet::ALL {
            assert_eq!(set.name().parse::<InstructionSet>(), Ok(set));
            assert_eq!(set.name().to_uppercase().parse::<InstructionSet>(), Ok(set));
        }
        assert_eq!("sse9".parse::<InstructionSet>(), Err(InstructionSetError::Unknown("sse9".into())));
    }

    #[test]
    fn the_portable_level_always_runs_and_the_best_is_available() {
        assert!(InstructionSet::Portable.is_available());
        assert!(InstructionSet::best_available().is_available());
        for set in InstructionSet::ALL {
            match set.kernels() {
                Ok(kernels) => assert_eq!(kernels.instruction_set(), set),
                Err(error) => {
                    assert!(matches!(error, InstructionSetError::Unavailable { set: missing, .. } if missing == set));
                    eprintln!("not available here: {set} ({error})");
                }
            }
        }
    }

    #[test]
    fn a_level_implies_the_levels_below_it() {
        for pair in InstructionSet::ALL.windows(2) {
            if pair[1].is_available() {
                assert!(pair[0].is_available(), "{} without {}", pair[1], pair[0]);
            }
        }
    }
}
