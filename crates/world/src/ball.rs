//! The ball (the CMPack'02 report, section 3.1): one Gaussian in field coordinates, updated from
//! the vision; while unseen it grows more uncertain, and once lost it is taken from the shared
//! world model, from a teammate that sees it.

use cmpack_geometry::frames::{Field, Robot};
use cmpack_geometry::{Gaussian2, Point2};
use cmpack_localization::PoseEstimate;
use nalgebra::Matrix2;

use crate::WorldParameters;
use crate::sighting::sighting_in_field;

/// Where the belief about the ball came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BallSource {
    /// This robot's own vision.
    Seen,
    /// A teammate's report, taken while this robot had lost the ball.
    Shared {
        /// The teammate's player number.
        player: u8,
    },
}

/// The ball as a teammate reports it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SharedBall {
    /// The teammate's player number.
    pub player: u8,
    /// Its ball estimate, field frame.
    pub position: Gaussian2<Field>,
    /// True when the teammate sees the ball itself (only those are taken).
    pub sees_ball: bool,
}

/// The belief about the ball.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallBelief {
    /// Where, field frame.
    pub position: Gaussian2<Field>,
    /// Where it came from.
    pub source: BallSource,
}

/// The ball tracker.
#[derive(Debug, Clone, PartialEq)]
pub struct BallModel {
    belief: Option<BallBelief>,
    last_seen: Option<f64>,
    last_update: f64,
}

impl BallModel {
    /// A tracker that knows nothing of the ball, at match time `now`.
    pub fn new(now: f64) -> Self {
        Self { belief: None, last_seen: None, last_update: now }
    }

    /// The belief, if there is one.
    pub fn belief(&self) -> Option<&BallBelief> {
        self.belief.as_ref()
    }

    /// When this robot last saw the ball itself, seconds.
    pub fn last_seen(&self) -> Option<f64> {
        self.last_seen
    }

    /// True when the ball has not been seen for longer than `ball_lost_after` (or never).
    pub fn is_lost(&self, now: f64, parameters: &WorldParameters) -> bool {
        self.last_seen.is_none_or(|seen| now - seen > parameters.ball_lost_after)
    }

    /// The ball in the robot frame of a robot at `robot`'s most probable pose.
    pub fn in_robot(&self, robot: &PoseEstimate) -> Option<Point2<Robot>> {
        Some(robot.robot_to_field().inverse_transform(self.belief?.position.mean))
    }

    /// Grows the uncertainty for the time since the last update.
    pub fn predict(&mut self, now: f64, parameters: &WorldParameters) {
        let elapsed = (now - self.last_update).max(0.0);
        self.last_update = self.last_update.max(now);
        if let Some(belief) = &mut self.belief {
            belief.position.covariance += Matrix2::identity() * (parameters.ball_variance_per_second * elapsed);
        }
    }

    /// Takes in the ball seen at `ball_in_robot` by a robot at `robot`: fused with the belief, or,
    /// when it is far from the belief (kicked, or the belief was a teammate's), started again from it.
    pub fn seen(&mut self, now: f64, ball_in_robot: Point2<Robot>, robot: &PoseEstimate, parameters: &WorldParameters) {
        self.predict(now, parameters);
        let sighting = sighting_in_field(
            ball_in_robot,
            &parameters.ball_range_deviation,
            &parameters.ball_bearing_deviation,
            robot,
        );
        if !sighting.is_finite() {
            return;
        }
        let fused = self.belief.filter(|belief| belief.source == BallSource::Seen).and_then(|belief| {
            let combined = Gaussian2::new(belief.position.mean, belief.position.covariance + sighting.covariance);
            let close = combined.mahalanobis_squared(&sighting.mean) <= parameters.ball_jump_gate.powi(2);
            close.then(|| belief.position.fuse(&sighting)).flatten()
        });
        self.belief = Some(BallBelief { position: fused.unwrap_or(sighting), source: BallSource::Seen });
        self.last_seen = Some(now);
    }

    /// Once the ball is lost, takes the most certain ball of the teammates that see it, if any.
    pub fn share(&mut self, now: f64, shared: &[SharedBall], parameters: &WorldParameters) {
        if !self.is_lost(now, parameters) {
            return;
        }
        let best = shared
            .iter()
            .filter(|ball| ball.sees_ball && ball.position.is_finite())
            .min_by(|a, b| a.position.covariance.trace().total_cmp(&b.position.covariance.trace()));
        if let Some(ball) = best {
            self.belief =
                Some(BallBelief { position: ball.position, source: BallSource::Shared { player: ball.player } });
            self.last_update = now;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn robot_at_centre() -> PoseEstimate {
        PoseEstimate { position: Gaussian2::isotropic(Point2::origin(), 0.01), heading: 0.0, heading_variance: 1e-4 }
    }

    fn teammate_sees(player: u8, x: f64, deviation: f64, sees_ball: bool) -> SharedBall {
        SharedBall { player, position: Gaussian2::isotropic(Point2::new(x, 0.0), deviation), sees_ball }
    }

    #[test]
    fn an_unseen_ball_grows_uncertain() {
        let parameters = WorldParameters::default();
        let mut ball = BallModel::new(0.0);
        ball.seen(0.0, Point2::new(1.0, 0.0), &robot_at_centre(), &parameters);
        let seen = ball.belief().unwrap().position.covariance.trace();
        ball.predict(2.0, &parameters);
        let later = ball.belief().unwrap().position.covariance.trace();
        assert!((later - seen - 2.0 * 2.0 * parameters.ball_variance_per_second).abs() < 1e-12);
    }

    #[test]
    fn the_shared_ball_is_taken_only_after_five_seconds_unseen_and_only_from_a_teammate_that_sees_it() {
        let parameters = WorldParameters::default();
        assert_eq!(parameters.ball_lost_after, 5.0);
        let mut ball = BallModel::new(0.0);
        ball.seen(0.0, Point2::new(1.0, 0.0), &robot_at_centre(), &parameters);
        let shared =
            [teammate_sees(2, -1.0, 0.05, true), teammate_sees(3, 2.0, 0.01, false), teammate_sees(4, 0.5, 0.2, true)];
        ball.share(4.9, &shared, &parameters);
        assert_eq!(ball.belief().unwrap().source, BallSource::Seen);
        ball.share(5.1, &shared, &parameters);
        let belief = ball.belief().unwrap();
        assert_eq!(belief.source, BallSource::Shared { player: 2 }, "the most certain teammate that sees it");
        assert_eq!(belief.position.mean, Point2::new(-1.0, 0.0));
        ball.seen(5.2, Point2::new(1.0, 0.0), &robot_at_centre(), &parameters);
        let belief = ball.belief().unwrap();
        assert_eq!(belief.source, BallSource::Seen);
        assert!(
            belief.position.mean.distance(&Point2::new(1.0, 0.0)) < 1e-9,
            "its own sighting replaces the shared one"
        );
    }

    #[test]
    fn sightings_close_together_are_fused_and_a_far_one_restarts_the_belief() {
        let parameters = WorldParameters::default();
        let mut ball = BallModel::new(0.0);
        ball.seen(0.0, Point2::new(1.0, 0.0), &robot_at_centre(), &parameters);
        ball.seen(0.04, Point2::new(1.02, 0.0), &robot_at_centre(), &parameters);
        let mean = ball.belief().unwrap().position.mean;
        assert!(mean.x > 1.0 && mean.x < 1.02, "{mean:?}");
        ball.seen(0.08, Point2::new(2.5, 1.0), &robot_at_centre(), &parameters);
        assert!(ball.belief().unwrap().position.mean.distance(&Point2::new(2.5, 1.0)) < 1e-9);
        assert_eq!(ball.in_robot(&robot_at_centre()).unwrap(), Point2::new(2.5, 1.0));
    }
}
