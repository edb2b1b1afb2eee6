//! Proof of what the processor has: a token per instruction set, made only by detection. Every
//! kernel compiled with `#[target_feature]` takes its set's token, so that a caller holding one may
//! call the kernel (the one `unsafe` that remains is the call itself, justified by the token).

/// The features of the AVX2 level, as `is_x86_feature_detected!` names them (kernels of the level
/// are compiled with these).
pub(crate) const AVX2_FEATURES: [&str; 5] = ["avx2", "bmi1", "bmi2", "lzcnt", "popcnt"];

/// The features the AVX-512 level adds to the AVX2 level's.
pub(crate) const AVX512_FEATURES: [&str; 5] = ["avx512f", "avx512bw", "avx512vbmi", "avx512vbmi2", "avx512vpopcntdq"];

/// Proof that this processor has AVX2, BMI1, BMI2, LZCNT and POPCNT.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Avx2Token {
    _detected: (),
}

/// Proof that this processor has AVX-512 F, BW, VBMI, VBMI2 and VPOPCNTDQ, and everything
/// [`Avx2Token`] proves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Avx512Token {
    _detected: (),
}

impl Avx2Token {
    /// The token, where the processor has the features.
    pub(crate) fn detect() -> Option<Self> {
        missing_avx2_features().is_empty().then_some(Self { _detected: () })
    }
}

impl Avx512Token {
    /// The token, where the processor has the features.
    pub(crate) fn detect() -> Option<Self> {
        (missing_avx2_features().is_empty() && missing_avx512_features().is_empty()).then_some(Self { _detected: () })
    }
}

/// The AVX2 level's features this processor lacks.
pub(crate) fn missing_avx2_features() -> Vec<&'static str> {
    let present = [
        is_x86_feature_detected!("avx2"),
        is_x86_feature_detected!("bmi1"),
        is_x86_feature_detected!("bmi2"),
        is_x86_feature_detected!("lzcnt"),
        is_x86_feature_detected!("popcnt"),
    ];
    AVX2_FEATURES.into_iter().zip(present).filter(|&(_, present)| !present).map(|(name, _)| name).collect()
}

/// The features the AVX-512 level adds that this processor lacks.
pub(crate) fn missing_avx512_features() -> Vec<&'static str> {
    let present = [
        is_x86_feature_detected!("avx512f"),
        is_x86_feature_detected!("avx512bw"),
        is_x86_feature_detected!("avx512vbmi"),
        is_x86_feature_detected!("avx512vbmi2"),
        is_x86_feature_detected!("avx512vpopcntdq"),
    ];
    AVX512_FEATURES.into_iter().zip(present).filter(|&(_, present)| !present).map(|(name, _)| name).collect()
}

/// Whether the processor is AMD's (or Hygon's, of the same design), whose vector gathers run as
/// microcode, about a cycle a lane: the classification prefers plain loads there.
pub(crate) fn runs_gathers_as_microcode() -> bool {
    let leaf = std::arch::x86_64::__cpuid(0);
    let mut vendor = [0u8; 12];
    for (bytes, register) in vendor.chunks_exact_mut(4).zip([leaf.ebx, leaf.edx, leaf.ecx]) {
        bytes.copy_from_slice(&register.to_le_bytes());
    }
    &vendor == b"AuthenticAMD" || &vendor == b"HygonGenuine"
}
