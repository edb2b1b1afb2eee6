//! Bytes of any kind are refused or read, never a panic; what is read is in range.

use proptest::prelude::*;

use super::super::layout::{MAX_PLAYER, PACKET_SIZE};
use super::super::{PacketRejection, TeamPacket, decode, encode};
use super::{positive_semi_definite, seal, valid_packet};

/// True when what `decode` accepted keeps the layout's promises.
fn in_range(packet: &TeamPacket) -> bool {
    let mut covariances = std::iter::once(packet.pose_uncertainty.position_covariance)
        .chain(packet.ball.map(|ball| ball.position.covariance));
    (1..=MAX_PLAYER).contains(&packet.player)
        && packet.robot_to_field.is_finite()
        && covariances.all(|covariance| positive_semi_definite(&covariance))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn any_bytes_are_refused_or_read_in_range(bytes in prop::collection::vec(any::<u8>(), 0..200), team in any::<u8>()) {
        if let Ok(packet) = decode(&bytes, team) {
            prop_assert!(in_range(&packet), "{packet:?}");
        }
    }

    #[test]
    fn any_fields_under_a_valid_header_and_checksum_are_refused_or_read_in_range(
        fields in prop::array::uniform::<_, PACKET_SIZE>(any::<u8>()),
    ) {
        let mut bytes = fields;
        bytes[..3].copy_from_slice(b"CM\x02");
        seal(&mut bytes);
        match decode(&bytes, bytes[3]) {
            Ok(packet) => prop_assert!(in_range(&packet), "{packet:?}"),
            Err(rejection) => prop_assert!(matches!(rejection, PacketRejection::OutOfRange(_)), "{rejection}"),
        }
    }

    #[test]
    fn a_truncated_packet_is_truncated(packet in valid_packet(), length in 0..PACKET_SIZE) {
        let bytes = encode(&packet);
        prop_assert_eq!(decode(&bytes[..length], packet.team), Err(PacketRejection::Truncated { length }));
    }

    #[test]
    fn a_damaged_packet_is_refused_or_read_in_range(
        packet in valid_packet(), offset in 0..PACKET_SIZE, value in any::<u8>(), team in any::<u8>(),
    ) {
        let mut bytes = encode(&packet);
        bytes[offset] = value;
        if let Ok(decoded) = decode(&bytes, team) {
            prop_assert!(in_range(&decoded), "{decoded:?}");
        }
    }
}
