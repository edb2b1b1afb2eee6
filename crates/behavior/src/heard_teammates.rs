//! What a robot has heard from its teammates: each one's latest team packet and when it came. The
//! bids for a teammate are computed from this alone (the CMPack'02 report, section 4.2).

use crate::TeamPacket;

/// A teammate's packet as it was received.
#[derive(Debug, Clone, PartialEq)]
pub struct HeardPacket {
    /// The packet.
    pub packet: TeamPacket,
    /// When it arrived, match time, seconds.
    pub received_at: f64,
}

/// The latest packet of each teammate heard from, by player number.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HeardTeammates {
    packets: Vec<HeardPacket>,
}

impl HeardTeammates {
    /// Takes in a packet received at `now`; one sent before the packet already held from that
    /// player (overtaken on the network) is dropped.
    pub fn heard(&mut self, packet: TeamPacket, now: f64) {
        let heard = HeardPacket { packet, received_at: now };
        match self.packets.iter_mut().find(|known| known.packet.player == heard.packet.player) {
            Some(known) if known.packet.sent_at <= heard.packet.sent_at => *known = heard,
            Some(_) => {}
            None => {
                self.packets.push(heard);
                self.packets.sort_by_key(|known| known.packet.player);
            }
        }
    }

    /// The teammates heard from within `timeout` seconds before `now`: the ones still playing.
    pub fn current(&self, now: f64, timeout: f64) -> impl Iterator<Item = &HeardPacket> + '_ {
        self.packets.iter().filter(move |known| now - known.received_at <= timeout)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{PoseUncertainty, Role};
    use cmpack_geometry::Isometry2;
    use cmpack_geometry::nalgebra::Matrix2;

    fn packet(player: u8, sent_at: f64) -> TeamPacket {
        TeamPacket {
            team: 1,
            player,
            sequence: 0,
            sent_at,
            robot_to_field: Isometry2::new(f64::from(player), 0.0, 0.0),
            pose_uncertainty: PoseUncertainty { position_covariance: Matrix2::identity(), heading_variance: 0.1 },
            ball: None,
            sees_ball: false,
            goalie: player == 1,
            penalised: false,
            role: Role::DefensiveSupporter,
        }
    }

    #[test]
    fn the_latest_sent_packet_of_each_teammate_is_kept_until_it_is_too_old() {
        let mut heard = HeardTeammates::default();
        heard.heard(packet(3, 1.0), 1.1);
        heard.heard(packet(2, 1.0), 1.2);
        heard.heard(packet(3, 0.5), 1.3);
        let players =
            |heard: &HeardTeammates, now| heard.current(now, 1.0).map(|known| known.packet.player).collect::<Vec<_>>();
        assert_eq!(players(&heard, 1.5), [2, 3]);
        assert_eq!(heard.current(1.5, 1.0).nth(1).map(|known| known.packet.sent_at), Some(1.0));
        heard.heard(packet(3, 1.5), 1.6);
        assert_eq!(players(&heard, 2.5), [3], "player 2 was last heard 1.3 s before");
    }
}
