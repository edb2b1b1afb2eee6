//! Fletcher's 16-bit checksum, which the last two bytes of a packet hold, so that a packet damaged
//! on the way is refused instead of read as a wrong position. It catches every change of one
//! byte but a 0x00 turned into 0xFF or back (both are 0 modulo 255).

/// Fletcher-16 of `bytes`: the running sum modulo 255 in the low byte, the sum of the running sums in the high one.
pub(super) fn fletcher16(bytes: &[u8]) -> u16 {
    let (mut sum, mut sum_of_sums) = (0u16, 0u16);
    for &byte in bytes {
        sum = (sum + u16::from(byte)) % 255;
        sum_of_sums = (sum_of_sums + sum) % 255;
    }
    (sum_of_sums << 8) | sum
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
}
