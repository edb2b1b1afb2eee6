//! The world model (the CMPack'02 report, section 3): the ball, the teammates and the opponents in
//! field coordinates, the goals in the robot's own, and the radial model of what is near, kept up
//! to date from the robot's pose estimate, its percepts and its teammates' messages.

use cmpack_field::Field;
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Robot;
use cmpack_localization::PoseEstimate;

use crate::sighting::sighting_in_field;
use crate::{BallModel, GoalPositions, Opponents, RadialModel, SharedBall, TeammateReport, Teammates, WorldParameters};

/// A robot the vision saw, by uniform colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeenRobot {
    /// Where, robot frame (on the ground).
    pub position_in_robot: Point2<Robot>,
    /// True when it wears this robot's team colour.
    pub teammate: bool,
}

/// Everything one robot believes about the field around it.
#[derive(Debug, Clone, PartialEq)]
pub struct WorldModel {
    parameters: WorldParameters,
    robot: Option<PoseEstimate>,
    /// The ball.
    pub ball: BallModel,
    /// The teammates, as they report themselves.
    pub teammates: Teammates,
    /// The opponents seen.
    pub opponents: Opponents,
    /// The goals.
    pub goals: GoalPositions,
    /// What the visual sonar saw near the robot.
    pub radial: RadialModel,
    shared_balls: Vec<(SharedBall, f64)>,
}

impl WorldModel {
    /// An empty world model of `field` at match time `now`.
    pub fn new(field: &Field, parameters: WorldParameters, radial: RadialModel, now: f64) -> Self {
        Self {
            parameters,
            robot: None,
            ball: BallModel::new(now),
            teammates: Teammates::default(),
            opponents: Opponents::default(),
            goals: GoalPositions::new(field),
            radial,
            shared_balls: Vec::new(),
        }
    }

    /// The constants in use.
    pub fn parameters(&self) -> &WorldParameters {
        &self.parameters
    }

    /// The robot's own pose estimate, as of the last update.
    pub fn robot(&self) -> Option<&PoseEstimate> {
        self.robot.as_ref()
    }

    /// Takes in a teammate's message: where it is, and its ball if it has one.
    pub fn heard(&mut self, now: f64, report: TeammateReport, ball: Option<SharedBall>) {
        self.shared_balls.retain(|(known, _)| known.player != report.player);
        self.teammates.heard(report);
        if let Some(ball) = ball {
            self.shared_balls.push((ball, now));
        }
    }

    /// One cycle: the pose estimate, the ball if seen, and the robots seen (teammates among them are dropped).
    pub fn update(&mut self, now: f64, robot: PoseEstimate, ball: Option<Point2<Robot>>, robots: &[SeenRobot]) {
        self.robot = Some(robot);
        match ball {
            Some(ball_in_robot) => self.ball.seen(now, ball_in_robot, &robot, &self.parameters),
            None => self.ball.predict(now, &self.parameters),
        }
        let fresh = self.parameters.ball_lost_after;
        self.shared_balls.retain(|(_, received)| now - received <= fresh);
        let shared: Vec<SharedBall> = self.shared_balls.iter().map(|(ball, _)| *ball).collect();
        self.ball.share(now, &shared, &self.parameters);
        for seen in robots.iter().filter(|seen| !seen.teammate) {
            let sighting = sighting_in_field(
                seen.position_in_robot,
                &self.parameters.robot_range_deviation,
                &self.parameters.robot_bearing_deviation,
                &robot,
            );
            self.opponents.seen(now, sighting, &self.parameters);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BallSource, RadialParameters};
    use cmpack_geometry::{Gaussian2, Isometry2};

    fn world() -> WorldModel {
        let radial = RadialModel::new(RadialParameters::default()).unwrap();
        WorldModel::new(&Field::default(), WorldParameters::default(), radial, 0.0)
    }

    fn robot_at(x: f64, y: f64, heading: f64) -> PoseEstimate {
        PoseEstimate { position: Gaussian2::isotropic(Point2::new(x, y), 0.02), heading, heading_variance: 1e-4 }
    }

    #[test]
    fn teammates_seen_are_dropped_and_opponents_seen_are_tracked_on_the_field() {
        let mut world = world();
        let robots = [
            SeenRobot { position_in_robot: Point2::new(1.0, 0.0), teammate: true },
            SeenRobot { position_in_robot: Point2::new(0.0, 1.0), teammate: false },
        ];
        world.update(0.0, robot_at(0.5, 0.0, std::f64::consts::FRAC_PI_2), None, &robots);
        let tracked = world.opponents.tracked();
        assert_eq!(tracked.len(), 1);
        assert!(tracked[0].position.mean.distance(&Point2::new(-0.5, 0.0)) < 1e-9, "{:?}", tracked[0]);
    }

    #[test]
    fn a_teammate_is_trusted_where_it_says_and_its_ball_is_used_once_the_ball_is_lost() {
        let mut world = world();
        let report = TeammateReport { player: 2, robot_to_field: Isometry2::new(-1.0, 0.5, 0.0), received_at: 0.0 };
        let ball =
            SharedBall { player: 2, position: Gaussian2::isotropic(Point2::new(0.3, 0.3), 0.05), sees_ball: true };
        world.update(0.0, robot_at(0.0, 0.0, 0.0), Some(Point2::new(1.0, 0.0)), &[]);
        for step in 1..=60 {
            let now = f64::from(step) * 0.1;
            world.heard(now, report, Some(ball));
            world.update(now, robot_at(0.0, 0.0, 0.0), None, &[]);
            let expected = if now > 5.0 { BallSource::Shared { player: 2 } } else { BallSource::Seen };
            assert_eq!(world.ball.belief().unwrap().source, expected, "at {now:.1} s");
        }
        assert_eq!(world.teammates.reports()[0].robot_to_field, report.robot_to_field);
    }
}
