//! Short lists of 64-bit keys sorted by an AVX-512 bitonic network: eight keys a register, up to
//! [`MAX_NETWORK_KEYS`], padded with the largest key; a few keys more are inserted one by one. A
//! real frame's per-colour lists hold 1 to 65 regions; the network sorts them in less time than the
//! standard sort, whose branches on comparisons no predictor learns (`docs/low-level-speed.md`).

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

use crate::low_level::x86::tokens::Avx512Token;

/// The fewest keys the network sorts: the standard sort's insertion sort is quicker below.
pub(crate) const MIN_NETWORK_KEYS: usize = 8;

/// The most keys the network sorts: eight registers of eight keys. Sixteen registers, sorted as
/// two halves and merged, took twice as long as the standard sort on 65 keys.
pub(crate) const MAX_NETWORK_KEYS: usize = 64;

/// The most keys past the network's that are inserted one by one into its sorted keys: up to
/// here that is quicker than the standard sort, past it slower.
const MAX_INSERTED_KEYS: usize = 4;

/// Sorts `keys` in increasing order with the network (and at most [`MAX_INSERTED_KEYS`] more
/// inserted) and returns true, or returns false and leaves them as they are for fewer than
/// [`MIN_NETWORK_KEYS`] or more than `MAX_NETWORK_KEYS + MAX_INSERTED_KEYS` keys.
pub(crate) fn sort_with_network(token: Avx512Token, keys: &mut [u64]) -> bool {
    let _ = token;
    let sorted_keys = MIN_NETWORK_KEYS..=MAX_NETWORK_KEYS + MAX_INSERTED_KEYS;
    if !sorted_keys.contains(&keys.len()) {
        return false;
    }
    let network_keys = keys.len().min(MAX_NETWORK_KEYS);
    let by_network = &mut keys[..network_keys];
    // SAFETY: the token proves AVX-512 F, and each network has room for its keys.
    unsafe {
        match network_keys {
            ..=8 => sort_registers::<1>(by_network),
            9..=16 => sort_registers::<2>(by_network),
            17..=32 => sort_registers::<4>(by_network),
            _ => sort_registers::<8>(by_network),
        }
    }
    for next in network_keys..keys.len() {
        let key = keys[next];
        let mut place = next;
        while place > 0 && keys[place - 1] > key {
            keys[place] = keys[place - 1];
            place -= 1;
        }
        keys[place] = key;
    }
    true
}

/// Sorts `keys` (at most `8 * R`, `R` a power of two) by the network over `R` registers, the
/// registers past the keys padded with the largest key, which sorts last.
///
/// # Safety
/// AVX-512 F must be present.
#[target_feature(enable = "avx512f")]
unsafe fn sort_registers<const R: usize>(keys: &mut [u64]) {
    const { assert!(R.is_power_of_two() && 8 * R <= MAX_NETWORK_KEYS) };
    assert!(keys.len() <= 8 * R);
    let present: [__mmask8; R] = std::array::from_fn(|register| {
        let count = keys.len().saturating_sub(8 * register).min(8);
        ((1u32 << count) - 1) as __mmask8
    });
    // SAFETY: each mask selects keys of the slice only.
    let mut registers: [__m512i; R] = std::array::from_fn(|register| unsafe {
        let from = keys.as_ptr().wrapping_add(8 * register);
        _mm512_mask_loadu_epi64(_mm512_set1_epi64(-1), present[register], from.cast())
    });
    network(&mut registers);
    for (register, sorted) in registers.into_iter().enumerate() {
        // SAFETY: as for the loads.
        unsafe {
            _mm512_mask_storeu_epi64(keys.as_mut_ptr().wrapping_add(8 * register).cast(), present[register], sorted)
        };
    }
}

/// The bitonic network's layers over `R` registers of keys (`R` a power of two): for each block
/// size from 2 to `8 * R`, a layer for each distance from half the block down to 1 (see [`layer`]).
/// Written out, so that every shuffle, mask and register is fixed.
#[inline(always)]
fn network<const R: usize>(registers: &mut [__m512i; R]) {
    macro_rules! block {
        ($block:literal: $($distance:literal)*) => {
            if 8 * R >= $block {
                $(layer(registers, $block, $distance);)*
            }
        };
    }
    block!(2: 1);
    block!(4: 2 1);
    block!(8: 4 2 1);
    block!(16: 8 4 2 1);
    block!(32: 16 8 4 2 1);
    block!(64: 32 16 8 4 2 1);
    const { assert!(MAX_NETWORK_KEYS == 64) };
}

/// One layer of the network: each key compared with the key `distance` places away (its index with
/// that bit flipped), and the pair put in increasing order where bit `block` of the lower index is
/// clear, decreasing where it is set. Distances of eight and more pair whole registers; shorter ones
/// pair lanes within each register, by a shuffle, a minimum, a maximum and a blend.
#[inline(always)]
fn layer<const R: usize>(registers: &mut [__m512i; R], block: usize, distance: usize) {
    // SAFETY: AVX-512 F is present wherever the network runs; no memory is touched.
    unsafe {
        if distance >= 8 {
            let register_distance = distance / 8;
            for low in (0..R).filter(|low| low & register_distance == 0) {
                let high = low | register_distance;
                let (least, most) = (
                    _mm512_min_epu64(registers[low], registers[high]),
                    _mm512_max_epu64(registers[low], registers[high]),
                );
                let increasing = (8 * low) & block == 0;
                (registers[low], registers[high]) = if increasing { (least, most) } else { (most, least) };
            }
            return;
        }
        for (register, keys) in registers.iter_mut().enumerate() {
            let partners = match distance {
                1 => _mm512_shuffle_epi32::<0b0100_1110>(*keys),
                2 => _mm512_permutex_epi64::<0b0100_1110>(*keys),
                _ => _mm512_shuffle_i64x2::<0b0100_1110>(*keys, *keys),
            };
            let (least, most) = (_mm512_min_epu64(*keys, partners), _mm512_max_epu64(*keys, partners));
            // A lane takes the larger of its pair where it is the upper lane of an increasing pair
            // or the lower lane of a decreasing one.
            let takes_most = (0..8).fold(0u8, |mask, lane| {
                let upper = lane & distance != 0;
                let decreasing = (8 * register + lane) & block != 0;
                mask | (u8::from(upper != decreasing) << lane)
            });
            *keys = _mm512_mask_blend_epi64(takes_most, least, most);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_network_sorts_as_the_standard_sort_does() {
        let Some(token) = Avx512Token::detect() else {
            eprintln!("skipped: the avx512 sorting network (this processor has no AVX-512)");
            return;
        };
        let mut next_byte = crate::low_level::test_bytes::byte_source(0x5be0_cd19_137e_2179);
        let mut next_key = |spread: u32| {
            let key = u64::from_le_bytes(std::array::from_fn(|_| next_byte()));
            // Few distinct keys too, so that ties and the padding's value occur.
            if spread == 0 { u64::MAX - key % 5 } else { key >> spread }
        };
        for length in MIN_NETWORK_KEYS..=MAX_NETWORK_KEYS + MAX_INSERTED_KEYS {
            for spread in [0, 1, 40, 60] {
                let keys: Vec<u64> = (0..length).map(|_| next_key(spread)).collect();
                let (mut sorted, mut network) = (keys.clone(), keys);
                sorted.sort_unstable();
                assert!(sort_with_network(token, &mut network));
                assert_eq!(network, sorted, "{length} keys");
            }
        }
        assert!(!sort_with_network(token, &mut vec![1; MAX_NETWORK_KEYS + MAX_INSERTED_KEYS + 1]));
        assert!(!sort_with_network(token, &mut [1; MIN_NETWORK_KEYS - 1]));
    }
}
