//! Independent random streams from one seed: each robot, the network and the world draw from their
//! own, so that what one of them draws never shifts another's, and a match repeats exactly. And
//! wyrand, a generator cheap enough to draw per pixel.

use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// The SplitMix64 finaliser: spreads a number's bits over the whole word.
fn mix(value: u64) -> u64 {
    let mut z = value.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// wyrand: a 64-bit counter stepped by an odd constant, each step multiplied (128 bits wide) with a
/// scrambled copy of itself and the two halves of the product folded together. One multiply a
/// draw; good enough for sensor noise, not for anything that must be hard to predict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WyRand {
    state: u64,
}

impl WyRand {
    /// The stream that starts from `seed`.
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    #[inline(always)]
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0xA076_1D64_78BD_642F);
        let product = u128::from(self.state) * u128::from(self.state ^ 0xE703_7ED1_A0B4_28DB);
        (product >> 64) as u64 ^ product as u64
    }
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
    fn wyrand_repeats_for_a_seed_and_its_bits_are_even() {
        let draws = |seed| {
            let mut stream = WyRand::new(seed);
            (0..4096).map(|_| stream.next_u64()).collect::<Vec<_>>()
        };
        assert_eq!(draws(3), draws(3));
        assert_ne!(draws(3), draws(4));
        // Each of the 64 bits is set in about half of the draws (binomial spread 32 of 4096).
        for bit in 0..64 {
            let set = draws(5).iter().filter(|draw| *draw >> bit & 1 == 1).count();
            assert!(set.abs_diff(2048) < 160, "bit {bit}: {set}");
        }
    }
}
