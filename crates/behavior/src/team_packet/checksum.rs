//! Fletcher's 16-bit checksum, which the last two bytes of a packet hold, so that a packet damaged
//! on the way is refused instead of read as a wrong position. It catches every change of one
//! byte but a 0x00 turned into 0xFF or back (both are 0 modulo 255).

/// The bytes whose sums fit in u32 before they must be taken modulo 255: after `n` bytes the sum
/// of sums is at most `254 + 254 n + 255 n (n + 1) / 2`.
const BYTES_PER_REDUCTION: usize = 5802;

const _: () = assert!(
    254 + 254 * BYTES_PER_REDUCTION + 255 * BYTES_PER_REDUCTION * (BYTES_PER_REDUCTION + 1) / 2 <= u32::MAX as usize
);

/// Fletcher-16 of `bytes`: the running sum modulo 255 in the low byte, the sum of the running sums in the high one.
pub(super) fn fletcher16(bytes: &[u8]) -> u16 {
    let (mut sum, mut sum_of_sums) = (0u32, 0u32);
    for chunk in bytes.chunks(BYTES_PER_REDUCTION) {
        for &byte in chunk {
            sum += u32::from(byte);
            sum_of_sums += sum;
        }
        sum %= 255;
        sum_of_sums %= 255;
    }
    ((sum_of_sums << 8) | sum) as u16
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fletcher16_gives_the_published_check_values() {
        assert_eq!(fletcher16(b"abcde"), 0xc8f0);
        assert_eq!(fletcher16(b"abcdef"), 0x2057);
        assert_eq!(fletcher16(b"abcdefgh"), 0x0627);
    }

    #[test]
    fn summing_in_chunks_agrees_with_taking_the_modulo_at_every_byte() {
        let bytes: Vec<u8> = (0..20_000u32).map(|index| 255 - (index % 7) as u8).collect();
        let (mut sum, mut sum_of_sums) = (0u16, 0u16);
        for &byte in &bytes {
            sum = (sum + u16::from(byte)) % 255;
            sum_of_sums = (sum_of_sums + sum) % 255;
        }
        assert_eq!(fletcher16(&bytes), (sum_of_sums << 8) | sum);
    }
}
