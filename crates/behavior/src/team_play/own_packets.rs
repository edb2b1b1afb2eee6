//! A robot's own last two team packets, so that it bids for itself on the packet its teammates
//! hold by now: one just sent is still on the network, and bidding on it while they bid on the one
//! before would let two robots each believe they won the same auction.

use crate::TeamPacket;

/// The robot's latest packet and the one before it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct OwnPackets {
    latest: Option<TeamPacket>,
    previous: Option<TeamPacket>,
}

impl OwnPackets {
    /// Takes note of the robot's last sent packet (the same one every frame until the next goes).
    pub fn note(&mut self, sent: Option<&TeamPacket>) {
        let Some(sent) = sent else { return };
        if self.latest.as_ref().is_none_or(|latest| latest.sent_at < sent.sent_at) {
            self.previous = self.latest.replace(sent.clone());
        }
    }

    /// The packet the teammates hold at `now`: the latest once it is `settle` seconds old, else the
    /// one before it (or the latest, if it is the first).
    pub fn as_heard(&self, now: f64, settle: f64) -> Option<&TeamPacket> {
        let latest = self.latest.as_ref()?;
        if now - latest.sent_at >= settle { Some(latest) } else { self.previous.as_ref().or(Some(latest)) }
    }
}

#[cfg(test)]
mod tests {
    use cmpack_geometry::Isometry2;
    use cmpack_geometry::nalgebra::Matrix2;

    use super::*;
    use crate::{PoseUncertainty, Role};

    fn packet(sent_at: f64) -> TeamPacket {
        TeamPacket {
            team: 1,
            player: 2,
            sequence: 0,
            sent_at,
            robot_to_field: Isometry2::new(0.0, 0.0, 0.0),
            pose_uncertainty: PoseUncertainty { position_covariance: Matrix2::identity(), heading_variance: 0.1 },
            ball: None,
            sees_ball: false,
            goalie: false,
            penalised: false,
            role: Role::DefensiveSupporter,
        }
    }

    #[test]
    fn a_packet_counts_once_it_has_had_time_to_arrive() {
        let mut own = OwnPackets::default();
        assert_eq!(own.as_heard(0.0, 0.2), None);
        own.note(Some(&packet(0.5)));
        assert_eq!(own.as_heard(0.55, 0.2).map(|heard| heard.sent_at), Some(0.5), "the first one at once");
        own.note(Some(&packet(1.0)));
        own.note(Some(&packet(1.0)));
        assert_eq!(own.as_heard(1.1, 0.2).map(|heard| heard.sent_at), Some(0.5), "still on the network");
        assert_eq!(own.as_heard(1.25, 0.2).map(|heard| heard.sent_at), Some(1.0));
    }
}
