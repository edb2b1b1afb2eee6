//! The tracks as the page carries them: each series over time (the frames' times, the ball's x,
//! the ball's y, then each robot's channels in turn) stored whole, one after another, as the
//! differences from one frame to the next, and the lot zlib-compressed. Robots and the ball move
//! little in 40 ms, so the differences are small and repeat: a 2 x 10 min match's 8.5 MB of tracks
//! pack into about 1.5 MB. The page's script inflates them (the browser's `DecompressionStream`)
//! and sums the differences back into the layout of [`crate::tracks`].
//!
//! Packed layout before compression, for `F` frames and `S` series of i16 (`2 + R x
//! ROBOT_CHANNELS`): `F` x i32, the times' differences (the first from zero); then per series `F`
//! x i16, its differences (the first from zero), wrapping at the i16 range so that the sum
//! restores each value exactly.

use std::io::Write;

use flate2::Compression;
use flate2::write::ZlibEncoder;

use crate::ViewError;

/// The packed, compressed form of `tracks`: the bytes of [`crate::tracks`]' layout for `frames`
/// frames, whose i16 part holds `series` values a frame.
pub fn pack_tracks(tracks: &[u8], frames: usize, series: usize) -> Result<Vec<u8>, ViewError> {
    let expected = frames * 4 + frames * series * 2;
    if tracks.len() != expected {
        return Err(ViewError::Packing(format!("tracks of {} bytes, not {expected}", tracks.len())));
    }
    let (times, values) = tracks.split_at(frames * 4);
    let mut packed = Vec::with_capacity(tracks.len());
    let mut previous_time = 0_i32;
    for time in times.chunks_exact(4) {
        let time = i32::from_le_bytes([time[0], time[1], time[2], time[3]]);
        packed.extend_from_slice(&time.wrapping_sub(previous_time).to_le_bytes());
        previous_time = time;
    }
    // The ball's two series come first in each frame, as the robots' do in the tracks; the
    // tracks hold every frame's ball before every frame's robots, so a frame's series are
    // scattered: the ball's at `2 f + s`, the robots' after all the balls.
    let value_at = |frame: usize, index: usize| {
        let offset = if index < 2 { 2 * frame + index } else { 2 * frames + frame * (series - 2) + index - 2 };
        i16::from_le_bytes([values[2 * offset], values[2 * offset + 1]])
    };
    for index in 0..series {
        let mut previous = 0_i16;
        for frame in 0..frames {
            let value = value_at(frame, index);
            packed.extend_from_slice(&value.wrapping_sub(previous).to_le_bytes());
            previous = value;
        }
    }
    compressed(&packed)
}

/// `bytes`, zlib-compressed (the page's script inflates them with the browser's `DecompressionStream`).
pub fn compressed(bytes: &[u8]) -> Result<Vec<u8>, ViewError> {
    let mut encoder = ZlibEncoder::new(Vec::with_capacity(bytes.len() / 4), Compression::default());
    encoder.write_all(bytes).and_then(|()| encoder.finish()).map_err(|error| ViewError::Packing(error.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    /// What the page's script does: inflate, then sum each series back into the tracks' layout.
    fn unpack(packed: &[u8], frames: usize, series: usize) -> Vec<u8> {
        let mut bytes = Vec::new();
        flate2::read::ZlibDecoder::new(packed).read_to_end(&mut bytes).unwrap();
        let mut tracks = vec![0_u8; bytes.len()];
        let mut time = 0_i32;
        for frame in 0..frames {
            time = time.wrapping_add(i32::from_le_bytes(bytes[4 * frame..4 * frame + 4].try_into().unwrap()));
            tracks[4 * frame..4 * frame + 4].copy_from_slice(&time.to_le_bytes());
        }
        let (differences, values) = (&bytes[4 * frames..], &mut tracks[4 * frames..]);
        for index in 0..series {
            let mut value = 0_i16;
            for frame in 0..frames {
                let at = 2 * (index * frames + frame);
                value = value.wrapping_add(i16::from_le_bytes([differences[at], differences[at + 1]]));
                let offset = if index < 2 { 2 * frame + index } else { 2 * frames + frame * (series - 2) + index - 2 };
                values[2 * offset..2 * offset + 2].copy_from_slice(&value.to_le_bytes());
            }
        }
        tracks
    }

    #[test]
    fn packing_keeps_every_value_and_shrinks_smooth_tracks() {
        let (frames, series) = (500, 2 + 2 * 3);
        let mut tracks = Vec::new();
        for frame in 0..frames {
            tracks.extend_from_slice(&(40 * frame as i32 + 40).to_le_bytes());
        }
        for frame in 0..frames {
            for coordinate in [frame as i16 * 7, -(frame as i16) * 3] {
                tracks.extend_from_slice(&coordinate.to_le_bytes());
            }
        }
        for frame in 0..frames {
            // Smooth paths, and values that jump across the whole i16 range (the wrap).
            let jumps = if frame % 2 == 0 { i16::MIN } else { i16::MAX };
            for value in [frame as i16, 1000 - frame as i16, jumps, 3, -(frame as i16), jumps] {
                tracks.extend_from_slice(&value.to_le_bytes());
            }
        }
        let packed = pack_tracks(&tracks, frames, series).unwrap();
        assert_eq!(unpack(&packed, frames, series), tracks);
        assert!(packed.len() * 10 < tracks.len(), "{} bytes packed from {}", packed.len(), tracks.len());
        assert!(matches!(pack_tracks(&tracks[1..], frames, series), Err(ViewError::Packing(_))));
    }
}
