//! Independent random streams from one seed: each robot, the network and the world draw from their
//! own, so that what one of them draws never shifts another's, and a match repeats exactly. And
//! SplitMix64, the cheap generator behind the mixing, for streams drawn per pixel.

use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// SplitMix64: a 64-bit counter stepped by an odd constant, each step's value spread over the whole
/// word; fast, and good enough for noise (not for anything that must be hard to predict).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The stream that starts from `seed`.
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    #[inline(always)]
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

/// The SplitMix64 finaliser: spreads a number's bits over the whole word.
fn mix(value: u64) -> u64 {
    SplitMix64::new(value).next_u64()
}

/// Stream `stream` of `seed`.
pub fn random_stream(seed: u64, stream: u64) -> Pcg64Mcg {
    Pcg64Mcg::seed_from_u64(mix(seed ^ mix(stream)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn streams_differ_by_seed_and_by_number_and_repeat() {
        let first = |seed, stream| random_stream(seed, stream).next_u64();
        assert_eq!(first(1, 2), first(1, 2));
        assert_ne!(first(1, 2), first(1, 3));
        assert_ne!(first(1, 2), first(2, 2));
        assert_ne!(first(0, 0), first(0, 1));
    }

    #[test]
    fn split_mix_gives_the_published_first_outputs_of_seed_zero() {
        let mut stream = SplitMix64::new(0);
        assert_eq!(stream.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(stream.next_u64(), 0x6E78_9E6A_A1B9_65F4);
    }
}
