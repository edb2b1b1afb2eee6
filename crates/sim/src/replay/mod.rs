//! The replay file of a match, and what other tools read from it.
//!
//! A replay is a gzip-compressed stream of JSON lines (version [`REPLAY_VERSION`]):
//!
//! - line 1, the header: `{"format": "cmpack-replay", "version": 2, "home", "away", "seed",
//!   "perception", "half_minutes", "frame_rate", "players": [{"team", "player"}...],
//!   "potential_fields": {...}}` (the supporters' field constants, as
//!   `config/behavior/potential_fields.toml` names them);
//! - then, in the order of match time, one line per record:
//!   - `{"frame": {"t", "ball": [x, y], "ball_held_by": {"team", "player"} | null, "robots": [...]}}`
//!     at 25 Hz, each robot `{"team", "player", "x", "y", "theta", "penalised", "posture":
//!     {"body_height", "body_pitch", "head_tilt", "head_pan", "head_roll"}, "belief": {"pose": [x, y,
//!     theta], "position_covariance": [xx, xy, yy], "heading_variance"} | null, "ball_belief":
//!     {"position": [x, y], "covariance": [xx, xy, yy]} | null, "sees_ball", "role", "support"?:
//!     {"role", "ball": [x, y], "attacker": [x, y] | null, "teammates": [[x, y]...], "target": [x, y]},
//!     "radial"?: {KIND: [[x, y]...]...}}`, where `support` (a supporter's plan, home frame) is there
//!     only while the robot plays a supporter and `radial` (the radial model's points by kind,
//!     robot frame) only on every fifth frame;
//!   - `{"message": {"t", "from": {"team", "player"}, "pose": [x, y, theta], "ball": [x, y] | null,
//!     "sees_ball"}}` for each team message sent (whether or not the network delivered it);
//!   - `{"event": {"t", "kind", ..., "team", "player"}}` for each of the referee's calls (a
//!     penalty's `"reason"` beside its kind, a half's `"half"`);
//!   - `{"camera": {"t", "player": {"team", "player"}, "width", "height", "class_runs": [[class,
//!     length]...], "percepts": [{"kind", "label", "bounds": [left, top, right, bottom]}...]}}`
//!     after the frame of its time, for each camera frame of the robot whose camera the match
//!     records (`cmpack match --record-camera`): its colour-class map row by row as runs, and
//!     the boxes of what its vision recognised;
//! - last, `{"players": [...]}`: each robot's numbers as `cmpack match --json` gives them.
//!
//! Everything is in the home team's field frame: metres, radians, seconds of match time. Lengths
//! and angles are kept to 1e-4, variances to 1e-10. A reader refuses a file of another version.

mod export;
mod file;
mod header;
mod summary;

pub use export::{ExportEvent, ExportFrame, export_frames};
pub use file::{Replay, ReplayError, read_replay, write_replay};
pub use header::{REPLAY_FORMAT, REPLAY_VERSION, ReplayHeader};
pub use summary::ReplaySummary;
