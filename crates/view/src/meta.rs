//! What the page knows besides the tracks, as one JSON document: the replay's header, the field,
//! the robots' footprint and camera's field of view, the role names, the referee's calls, the team messages and each robot's
//! numbers at the end.

use cmpack_aibo::HeadGeometry;
use cmpack_field::Field;
use cmpack_sim::physics::PhysicsParameters;
use cmpack_sim::referee::RefereeEvent;
use cmpack_sim::replay::{Replay, ReplayHeader};
use cmpack_sim::simulated_match::PlayerStats;
use serde::Serialize;

use crate::ViewError;
use crate::camera_frames::CameraMeta;
use crate::radial_points::{RADIAL_BINS, RADIAL_KINDS, RADIAL_STEP};
use crate::support_fields::FieldGridLayout;
use crate::tracks::{ROBOT_CHANNELS, RobotChannel, RobotFlag};

/// The version of the page's data layout (this document and the tracks), read by its script.
pub const PAGE_LAYOUT_VERSION: u32 = 4;

/// A robot's footprint around its robot frame's origin (the neck), metres, as the physics has it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Footprint {
    /// Ahead of the neck.
    pub front: f64,
    /// Behind the neck.
    pub back: f64,
    /// Half the width.
    pub half_width: f64,
}

/// A team message as the page draws it: sent at `t` by the robot at index `robot` of the header,
/// with the pose `[x, y, theta]` and the ball `[x, y]` it carried, and whether the sender saw the ball.
pub type MessageRow = (f64, usize, [f64; 3], Option<[f64; 2]>, bool);

/// The document.
#[derive(Debug, Serialize)]
pub struct PageMeta<'a> {
    /// [`PAGE_LAYOUT_VERSION`].
    pub layout: u32,
    /// The replay's header: teams, seed, perception, half length, frame rate, robots.
    pub header: &'a ReplayHeader,
    /// The field the match was played on.
    pub field: &'a Field,
    /// Every robot's footprint.
    pub footprint: Footprint,
    /// The camera's horizontal field of view, radians (the ERS-210's).
    pub camera_horizontal_fov: f64,
    /// Frames in the tracks.
    pub frames: usize,
    /// Channels per robot per frame in the tracks.
    pub robot_channels: usize,
    /// The channels' names, in the tracks' order.
    pub channels: Vec<&'static str>,
    /// The flags' names and bits.
    pub flags: Vec<(&'static str, i16)>,
    /// The role names the tracks' role channel indexes.
    pub roles: &'a [String],
    /// The referee's calls.
    pub events: &'a [RefereeEvent],
    /// The team messages sent.
    pub messages: Vec<MessageRow>,
    /// Each robot's numbers at the end of the match.
    pub players: &'a [PlayerStats],
    /// Where the cells of the supporters' sampled fields are, and how many fields there are.
    pub support_fields: FieldGridLayout,
    /// The names of the radial model's kinds, in the order the radial bins give them.
    pub radial_kinds: Vec<&'static str>,
    /// The radial bins in a full turn.
    pub radial_bins: usize,
    /// The radial bins' distance step, metres.
    pub radial_step: f64,
    /// The recorded camera, if the match recorded one.
    pub camera: Option<CameraMeta>,
}

impl<'a> PageMeta<'a> {
    /// The document for `replay` on `field`, whose tracks name `roles`, whose supporters' fields
    /// are laid out as `support_fields`, with its recorded `camera`; a message from a robot the
    /// header does not list is an error.
    pub fn new(
        replay: &'a Replay,
        field: &'a Field,
        roles: &'a [String],
        support_fields: FieldGridLayout,
        camera: Option<CameraMeta>,
    ) -> Result<Self, ViewError> {
        let players = &replay.header.players;
        let messages = replay
            .record
            .messages
            .iter()
            .map(|message| {
                let robot = players
                    .iter()
                    .position(|id| *id == message.from)
                    .ok_or(ViewError::UnknownSender { t: message.t, player: message.from.player })?;
                Ok((message.t, robot, message.pose, message.ball, message.sees_ball))
            })
            .collect::<Result<_, ViewError>>()?;
        let physics = PhysicsParameters::default();
        Ok(Self {
            layout: PAGE_LAYOUT_VERSION,
            header: &replay.header,
            field,
            footprint: Footprint {
                front: physics.robot_front,
                back: physics.robot_back,
                half_width: physics.robot_half_width,
            },
            camera_horizontal_fov: HeadGeometry::default().horizontal_fov,
            frames: replay.record.frames.len(),
            robot_channels: ROBOT_CHANNELS,
            channels: RobotChannel::ALL.map(RobotChannel::name).to_vec(),
            flags: RobotFlag::ALL.map(|flag| (flag.name(), flag as i16)).to_vec(),
            roles,
            events: &replay.record.events,
            messages,
            players: &replay.players,
            support_fields,
            radial_kinds: RADIAL_KINDS.map(|kind| kind.name()).to_vec(),
            radial_bins: RADIAL_BINS,
            radial_step: RADIAL_STEP,
            camera,
        })
    }
}
