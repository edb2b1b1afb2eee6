//! The bytes sit where the module's table says, and a packet takes 41 of the 128 allowed.

use std::f64::consts::PI;

use super::super::layout::{
    CORRELATION_PER_STEP, CORRELATION_STEPS, HEADING_STEPS, MAX_PACKET_SIZE, PACKET_SIZE, RADIANS_PER_STEP,
};
use super::super::{TeamPacket, encode};
use super::{sample_bytes, sample_packet};

fn u16_at(bytes: &[u8], offset: usize) -> u16 {
    u16::from_le_bytes([bytes[offset], bytes[offset + 1]])
}

fn i16_at(bytes: &[u8], offset: usize) -> i16 {
    i16::from_le_bytes([bytes[offset], bytes[offset + 1]])
}

#[test]
fn a_packet_takes_41_bytes_within_the_128_allowed() {
    assert_eq!(PACKET_SIZE, 41);
    assert_eq!(sample_bytes().len(), PACKET_SIZE);
    assert!(sample_bytes().len() <= MAX_PACKET_SIZE);
}

#[test]
fn the_limits_in_steps_are_pi_and_a_correlation_of_one() {
    assert_eq!(HEADING_STEPS, (PI / RADIANS_PER_STEP).round() as i16);
    assert_eq!(CORRELATION_STEPS, (1.0 / CORRELATION_PER_STEP).round() as i16);
}

#[test]
fn every_field_is_at_the_offset_the_table_gives() {
    let bytes = sample_bytes();
    assert_eq!(&bytes[..7], &[b'C', b'M', 2, 7, 3, 3, 0b110]);
    assert_eq!(u16_at(&bytes, 7), 0x1234);
    assert_eq!(u32::from_le_bytes([bytes[9], bytes[10], bytes[11], bytes[12]]), 65_536);
    assert_eq!([i16_at(&bytes, 13), i16_at(&bytes, 15), i16_at(&bytes, 17)], [-1500, 750, 10_000]);
    assert_eq!([u16_at(&bytes, 19), u16_at(&bytes, 21)], [200, 100]);
    assert_eq!([i16_at(&bytes, 23), i16_at(&bytes, 25)], [0, 500]);
    assert_eq!([i16_at(&bytes, 27), i16_at(&bytes, 29)], [400, -300]);
    let ball = sample_packet().ball.unwrap().position.covariance;
    let deviations = [ball[(0, 0)].sqrt(), ball[(1, 1)].sqrt()].map(|deviation| (deviation * 1000.0).round() as u16);
    assert_eq!([u16_at(&bytes, 31), u16_at(&bytes, 33)], deviations);
    let correlation = ball[(0, 1)] / (ball[(0, 0)] * ball[(1, 1)]).sqrt();
    assert_eq!(i16_at(&bytes, 35), (correlation * 10_000.0).round() as i16);
    assert_eq!(u16_at(&bytes, 37), 25);
}

#[test]
fn without_a_ball_its_bytes_are_zero_and_its_flag_clear() {
    let packet = TeamPacket { ball: None, sees_ball: false, ..sample_packet() };
    let bytes = encode(&packet);
    assert_eq!(bytes[6], 0);
    assert!(bytes[27..39].iter().all(|&byte| byte == 0));
}
