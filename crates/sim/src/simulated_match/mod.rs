//! A simulated match: every robot running the real stack (rendered camera frames through the
//! vision, or modelled percepts, then PCBL, the world model, its team's play, the motion system), their bodies and the ball in the physics, the referee, the team network, and the record.

mod camera_record;
mod player;
mod radial_record;
mod record;
mod run;
mod setup;
mod squad;
mod stats;
mod support_record;
mod team_frame;
mod team_play;

pub use camera_record::{CameraFrame, PerceptBox};
pub use player::{FieldTruth, MatchPlayer, PlayerStep, uniform};
pub use radial_record::{RADIAL_RECORD_EVERY, RadialRecord};
pub use record::{
    BallBelief, MatchFrame, MatchRecord, PlayerId, PoseBelief, PostureFrame, RECORD_LENGTH_STEPS,
    RECORD_VARIANCE_STEPS, RobotFrame, RobotTruth, SentMessage, recorded_covariance, recorded_length,
    recorded_variance,
};
pub use run::{CAMERA_EVERY, MOTION_FRAME, SimulatedMatch};
pub use setup::{MatchSetup, Perception};
pub use stats::{PlayCounts, PlayerStats, player_stats};
pub use support_record::SupportRecord;
pub use team_frame::{gaussian_to_home, point_to_home, team_to_home};
pub use team_play::TeamPlay;
