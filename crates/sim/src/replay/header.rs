//! The first line of a replay: what the file is, its version, and what match it records.

use cmpack_behavior::potential_fields::PotentialParameters;
use serde::{Deserialize, Serialize};

use crate::simulated_match::{CAMERA_EVERY, MOTION_FRAME, PlayerId};

/// The `format` every replay's header names.
pub const REPLAY_FORMAT: &str = "cmpack-replay";
/// The version of the replay's layout this code writes and reads.
pub const REPLAY_VERSION: u32 = 2;

/// The header of a replay.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReplayHeader {
    /// Always [`REPLAY_FORMAT`].
    pub format: String,
    /// The layout's version, [`REPLAY_VERSION`] when this code wrote it.
    pub version: u32,
    /// The home team's play (red, kicks off first).
    pub home: String,
    /// The away team's play (blue).
    pub away: String,
    /// The seed of every random stream.
    pub seed: u64,
    /// How the robots perceived: `rendered` or `modelled`.
    pub perception: String,
    /// The length of a half, minutes.
    pub half_minutes: f64,
    /// Recorded frames per second.
    pub frame_rate: f64,
    /// The robots, in the order every frame lists them.
    pub players: Vec<PlayerId>,
    /// The CMPack supporters' potential fields the match was played with (a viewer draws a
    /// supporter's field from them and the plan the frame records).
    pub potential_fields: PotentialParameters,
}

impl ReplayHeader {
    /// The header of this code's version for a match of `home` against `away` with `players`,
    /// its supporters' fields the default ones.
    pub fn current(
        home: &str,
        away: &str,
        seed: u64,
        perception: &str,
        half_minutes: f64,
        players: Vec<PlayerId>,
    ) -> Self {
        Self {
            format: REPLAY_FORMAT.to_owned(),
            version: REPLAY_VERSION,
            home: home.to_owned(),
            away: away.to_owned(),
            seed,
            perception: perception.to_owned(),
            half_minutes,
            frame_rate: 1.0 / (MOTION_FRAME * CAMERA_EVERY as f64),
            players,
            potential_fields: PotentialParameters::default(),
        }
    }

    /// The header with the supporters' fields played with set to `potential_fields`.
    pub fn with_potential_fields(self, potential_fields: PotentialParameters) -> Self {
        Self { potential_fields, ..self }
    }
}
