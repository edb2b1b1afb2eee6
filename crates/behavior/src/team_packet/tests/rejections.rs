//! Each reason a packet is refused, from a packet made to have it, and counted.

use super::super::layout::PACKET_SIZE;
use super::super::{PacketField, PacketRejection, RejectionCounts, TeamPacket, decode};
use super::{sample_bytes, sample_packet, seal};

/// The sample with `change` made to its bytes and the checksum made to match again.
fn resealed(change: impl FnOnce(&mut [u8; PACKET_SIZE])) -> [u8; PACKET_SIZE] {
    let mut bytes = sample_bytes();
    change(&mut bytes);
    seal(&mut bytes);
    bytes
}

fn decode_sample_team(bytes: &[u8]) -> Result<TeamPacket, PacketRejection> {
    decode(bytes, sample_packet().team)
}

#[test]
fn the_sample_is_accepted() {
    assert!(decode_sample_team(&sample_bytes()).is_ok());
}

#[test]
fn short_and_long_packets_are_truncated_and_oversized() {
    let bytes = sample_bytes();
    assert_eq!(decode_sample_team(&bytes[..2]), Err(PacketRejection::Truncated { length: 2 }));
    assert_eq!(decode_sample_team(&bytes[..PACKET_SIZE - 1]), Err(PacketRejection::Truncated { length: 40 }));
    let longer = [&bytes[..], &[0]].concat();
    assert_eq!(decode_sample_team(&longer), Err(PacketRejection::Oversized { length: 42 }));
}

#[test]
fn another_format_another_version_and_damage_are_told_apart() {
    let mut standard_platform = sample_bytes();
    standard_platform[..4].copy_from_slice(b"SPL ");
    assert_eq!(decode_sample_team(&standard_platform), Err(PacketRejection::NotATeamPacket));
    let mut version_3 = sample_bytes();
    version_3[2] = 3;
    assert_eq!(decode_sample_team(&version_3[..20]), Err(PacketRejection::WrongVersion { version: 3 }));
    let mut version_1 = sample_bytes();
    version_1[2] = 1;
    assert_eq!(decode_sample_team(&version_1), Err(PacketRejection::WrongVersion { version: 1 }));
    let mut damaged = sample_bytes();
    damaged[14] ^= 0x10;
    assert_eq!(decode_sample_team(&damaged), Err(PacketRejection::ChecksumMismatch));
}

#[test]
fn a_packet_of_another_team_is_foreign() {
    assert_eq!(decode(&sample_bytes(), 8), Err(PacketRejection::ForeignTeam { team: 7, expected: 8 }));
}

/// Out-of-range packets, each with the field it breaks.
fn out_of_range_packets() -> Vec<([u8; PACKET_SIZE], PacketField)> {
    vec![
        (resealed(|bytes| bytes[4] = 0), PacketField::Player),
        (resealed(|bytes| bytes[4] = 5), PacketField::Player),
        (resealed(|bytes| bytes[5] = 4), PacketField::Role),
        (resealed(|bytes| bytes[6] = 0b1_0000), PacketField::Flags),
        (resealed(|bytes| bytes[17..19].copy_from_slice(&31_417i16.to_le_bytes())), PacketField::Heading),
        (resealed(|bytes| bytes[17..19].copy_from_slice(&i16::MIN.to_le_bytes())), PacketField::Heading),
        (resealed(|bytes| bytes[23..25].copy_from_slice(&10_001i16.to_le_bytes())), PacketField::PositionCorrelation),
        (resealed(|bytes| bytes[35..37].copy_from_slice(&(-10_001i16).to_le_bytes())), PacketField::BallCorrelation),
    ]
}

#[test]
fn each_field_out_of_range_is_named() {
    for (bytes, field) in out_of_range_packets() {
        assert_eq!(decode_sample_team(&bytes), Err(PacketRejection::OutOfRange(field)));
    }
    assert_eq!(
        PacketRejection::OutOfRange(PacketField::BallCorrelation).to_string(),
        "a team packet whose ball correlation is out of range"
    );
}

#[test]
fn the_counts_count_each_reason() {
    let bytes = sample_bytes();
    let mut version_3 = bytes;
    version_3[2] = 3;
    let mut damaged = bytes;
    damaged[40] ^= 1;
    let mut counts = RejectionCounts::default();
    let refused = [
        decode_sample_team(&bytes[..9]),
        decode_sample_team(&[&bytes[..], &bytes[..]].concat()),
        decode_sample_team(b"SPL packet"),
        decode_sample_team(&version_3),
        decode_sample_team(&damaged),
        decode(&bytes, 0),
        decode(&bytes, 0),
    ]
    .into_iter()
    .chain(out_of_range_packets().into_iter().map(|(bytes, _)| decode_sample_team(&bytes)));
    for result in refused {
        counts.count(&result.unwrap_err());
    }
    let expected = RejectionCounts {
        truncated: 1,
        oversized: 1,
        not_a_team_packet: 1,
        wrong_version: 1,
        checksum_mismatch: 1,
        foreign_team: 2,
        out_of_range: 8,
    };
    assert_eq!(counts, expected);
    assert_eq!(counts.total(), 15);
}
