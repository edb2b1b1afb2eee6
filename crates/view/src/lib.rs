//! The match viewer: `page_html` turns a replay into one self-contained HTML page (style, scripts
//! and data inside it) that plays the match on a canvas: the field, the robots and the ball, a
//! chosen robot's beliefs, the team messages, the score, the clock and the referee's calls, with
//! play, speed, a timeline and keyboard controls.

mod base64;
mod camera_frames;
mod meta;
mod pack;
mod page;
mod radial_points;
mod support_fields;
mod tracks;

pub use camera_frames::{CameraMeta, encode_camera_frames};
pub use meta::{Footprint, MessageRow, PAGE_LAYOUT_VERSION, PageMeta};
pub use pack::pack_tracks;
pub use page::page_html;
pub use radial_points::{RADIAL_BINS, RADIAL_KINDS, RADIAL_STEP, encode_radial_points};
pub use support_fields::{FIELD_CELL, FieldGridLayout, NO_FIELD, SupportFields, TOP_QUANTILE};
pub use tracks::{ROBOT_CHANNELS, RobotChannel, RobotFlag, Tracks, encode_tracks};

use thiserror::Error;

/// Why a page could not be made.
#[derive(Debug, Error)]
pub enum ViewError {
    /// The replay holds no frame to show.
    #[error("the replay holds no frames: there is nothing to show")]
    NoFrames,
    /// A frame's robots are not the header's, in its order.
    #[error("the frame at {t} s holds {found} robots other than the header's {expected} in their order")]
    FrameRobots {
        /// The frame's match time.
        t: f64,
        /// Robots in the frame.
        found: usize,
        /// Robots the header lists.
        expected: usize,
    },
    /// A frame's time is not after the frame before it.
    #[error("the frame at {t} s does not come after the frame before it")]
    FrameOrder {
        /// The frame's match time.
        t: f64,
    },
    /// A team message's sender is not among the header's robots.
    #[error("the team message sent at {t} s comes from player {player}, whom the header does not list")]
    UnknownSender {
        /// When it was sent.
        t: f64,
        /// Its player number.
        player: u8,
    },
    /// The page's template is malformed (a fault of this build, never of the replay).
    #[error("the page template: {0}")]
    Template(String),
    /// The tracks could not be packed (a fault of this build, never of the replay).
    #[error("packing the page's tracks: {0}")]
    Packing(String),
    /// The replay holds something the page cannot draw.
    #[error("{0}")]
    Replay(String),
    /// The document could not be written as JSON.
    #[error("the page's data: {0}")]
    Json(#[from] serde_json::Error),
}
