//! Where the head points: at the ball while it was seen lately (with a glance round for landmarks
//! every few seconds, so localization does not starve), else the landmark scan.

use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_behavior::Look;
use cmpack_config::{InvalidField, checks};
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Robot;
use serde::{Deserialize, Serialize};

use crate::HeadScan;

/// How the head is driven (radians, seconds, metres).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HeadControl {
    /// The scan used when there is nothing to track.
    pub scan: HeadScan,
    /// The scan used to look for a lost ball: low, round the robot's feet.
    pub ball_search: HeadScan,
    /// The ball is tracked while it was seen within this many seconds.
    pub track_after_seen: f64,
    /// While tracking, a glance round for landmarks comes this often, seconds ...
    pub glance_period: f64,
    /// ... and lasts this long, seconds.
    pub glance_time: f64,
    /// The height of the camera above the ground when aiming at the ball, metres.
    pub camera_height: f64,
}

impl Default for HeadControl {
    fn default() -> Self {
        Self {
            scan: HeadScan::default(),
            ball_search: HeadScan { pan_amplitude: 1.4, sweep_time: 1.2, high_tilt: -0.35, low_tilt: -0.75 },
            track_after_seen: 1.0,
            glance_period: 5.0,
            glance_time: 1.6,
            camera_height: 0.21,
        }
    }
}

impl HeadControl {
    /// Times positive (the glance shorter than its period) and the camera above the ground.
    pub fn validate(&self, field: &str) -> Result<(), InvalidField> {
        self.scan.validate(&format!("{field}.scan"))?;
        self.ball_search.validate(&format!("{field}.ball_search"))?;
        for (name, value) in [
            ("track_after_seen", self.track_after_seen),
            ("glance_period", self.glance_period),
            ("camera_height", self.camera_height),
        ] {
            checks::positive(&format!("{field}.{name}"), value)?;
        }
        checks::non_negative(&format!("{field}.glance_time"), self.glance_time)?;
        if self.glance_time >= self.glance_period {
            return Err(InvalidField::new(format!("{field}.glance_time"), "must be shorter than glance_period"));
        }
        Ok(())
    }

    /// The head angles at `time` for `look`: `ball` is the ball in the robot frame with the time it
    /// was last seen, `ball_radius` its radius; the body stands as `posture`.
    pub fn angles(
        &self,
        time: f64,
        look: Look,
        ball: Option<(Point2<Robot>, f64)>,
        ball_radius: f64,
        posture: &BodyPosture,
        head: &HeadGeometry,
    ) -> HeadAngles {
        let glancing = time.rem_euclid(self.glance_period) < self.glance_time;
        let tracked = ball.filter(|(_, seen)| {
            matches!(look, Look::Ball | Look::SearchBall) && time - seen <= self.track_after_seen && !glancing
        });
        let (tilt, pan) = match tracked {
            Some((ball_in_robot, _)) => {
                let distance = ball_in_robot.coords().norm().max(0.05);
                let down = (self.camera_height - ball_radius).atan2(distance);
                (posture.angle() - down, ball_in_robot.coords().angle())
            }
            None if look == Look::SearchBall => self.ball_search.at(time),
            None if look == Look::Hold => (head.tilt.min, 0.0),
            None => self.scan.at(time),
        };
        HeadAngles::clamped(tilt, pan, 0.0, head)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ball_seen_lately_is_looked_at_and_otherwise_the_head_scans() {
        let (control, head, posture) = (HeadControl::default(), HeadGeometry::default(), BodyPosture::default());
        let now = 10.0 + control.glance_time + 0.1;
        let ball = Some((Point2::new(0.5, 0.5), now - 0.2));
        let tracking = control.angles(now, Look::Ball, ball, 0.0425, &posture, &head);
        assert!((tracking.pan() - std::f64::consts::FRAC_PI_4).abs() < 1e-9 && tracking.tilt() < 0.0, "{tracking:?}");
        let near = control.angles(now, Look::Ball, Some((Point2::new(0.1, 0.0), now - 0.2)), 0.0425, &posture, &head);
        assert!(near.tilt() < tracking.tilt(), "a nearer ball is looked at lower down");
        let scanning = control.angles(now, Look::Scan, ball, 0.0425, &posture, &head);
        assert_eq!((scanning.tilt(), scanning.pan()), control.scan.at(now));
        let searching = control.angles(now + 3.0, Look::SearchBall, ball, 0.0425, &posture, &head);
        assert_eq!((searching.tilt(), searching.pan()), control.ball_search.at(now + 3.0));
        assert!(searching.tilt() <= control.ball_search.high_tilt, "the search looks low");
        let stale = control.angles(now + 1.5, Look::Ball, ball, 0.0425, &posture, &head);
        assert_eq!((stale.tilt(), stale.pan()), control.scan.at(now + 1.5), "a ball unseen for 1.7 s is not tracked");
        let glance = control.angles(15.0, Look::Ball, Some((Point2::new(0.5, 0.5), 14.9)), 0.0425, &posture, &head);
        assert_eq!((glance.tilt(), glance.pan()), control.scan.at(15.0), "every glance_period a glance round");
        assert!(HeadControl { glance_time: 6.0, ..control }.validate("head").is_err());
    }

    #[test]
    fn holding_presses_the_head_down_straight_ahead_whether_or_not_the_ball_is_seen() {
        let (control, head, posture) = (HeadControl::default(), HeadGeometry::default(), BodyPosture::default());
        for ball in [None, Some((Point2::new(0.1, 0.0), 9.9))] {
            let holding = control.angles(10.0, Look::Hold, ball, 0.0425, &posture, &head);
            assert_eq!((holding.tilt(), holding.pan()), (head.tilt.min, 0.0));
        }
    }
}
