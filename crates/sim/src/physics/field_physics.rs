//! The field's physics, on rapier2d: the ball (rolling friction, bouncing off the walls, the goals'
//! insides and the robots), the walls and goal boxes, and the robots as boxes of the ERS-210's
//! footprint that are driven to where their walks take them, and that push and are pushed. A
//! robot whose trap closes on the ball holds it under its chin: the ball then moves with that
//! robot's body until it is struck or let go.

use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2, Vector2, angle_difference};
use rapier2d::math::{Rotation, Vector as RapierVector};
use rapier2d::prelude::{
    CoefficientCombineRule, ColliderBuilder, ColliderHandle, PhysicsWorld, RigidBodyBuilder, RigidBodyHandle,
};

use crate::StrikeContact;
use crate::physics::{PhysicsParameters, wall_outline};

/// A point as rapier takes it (single precision).
fn to_rapier(x: f64, y: f64) -> RapierVector {
    RapierVector::new(x as f32, y as f32)
}

/// The ball's shape and surface.
fn ball_collider(radius: f64, parameters: &PhysicsParameters) -> ColliderBuilder {
    ColliderBuilder::ball(radius as f32)
        .mass(parameters.ball_mass as f32)
        .restitution(parameters.ball_restitution as f32)
        .restitution_combine_rule(CoefficientCombineRule::Min)
        .friction(parameters.friction as f32)
}

/// The ball, the walls and the robots, stepped every `motion_frames_per_step` motion frames.
pub struct FieldPhysics {
    world: PhysicsWorld,
    parameters: PhysicsParameters,
    ball: RigidBodyHandle,
    ball_radius: f64,
    robots: Vec<RigidBodyHandle>,
    /// The robot holding the ball, and the ball's shape on its body while it does.
    holder: Option<(usize, ColliderHandle)>,
    step_time: f64,
}

impl FieldPhysics {
    /// The walls of `field`, the ball at `ball_in_field`, a robot at each of `robots`; steps of `step_time` seconds.
    pub fn new(
        field: &Field,
        parameters: PhysicsParameters,
        ball_in_field: Point2<FieldFrame>,
        robots: &[Isometry2<Robot, FieldFrame>],
        step_time: f64,
    ) -> Self {
        let mut world = PhysicsWorld { gravity: RapierVector::ZERO, ..PhysicsWorld::default() };
        world.integration_parameters.dt = step_time as f32;
        world.integration_parameters.num_solver_iterations = parameters.solver_iterations as usize;
        let outline: Vec<RapierVector> = wall_outline(field).iter().map(|point| to_rapier(point.x, point.y)).collect();
        let walls = ColliderBuilder::polyline(outline, None)
            .restitution(parameters.ball_restitution as f32)
            .friction(parameters.friction as f32);
        world.insert_collider(walls, None);
        let ball = RigidBodyBuilder::dynamic()
            .translation(to_rapier(ball_in_field.x, ball_in_field.y))
            .lock_rotations()
            .ccd_enabled(true)
            .can_sleep(false);
        let ball_radius = field.ball.radius();
        let (ball, _) = world.insert(ball, ball_collider(ball_radius, &parameters));
        let mut physics = Self { world, parameters, ball, ball_radius, robots: Vec::new(), holder: None, step_time };
        for robot in robots {
            physics.add_robot(robot);
        }
        physics
    }

    fn add_robot(&mut self, robot_to_field: &Isometry2<Robot, FieldFrame>) {
        let parameters = &self.parameters;
        let half_length = (parameters.robot_front + parameters.robot_back) / 2.0;
        let centre = (parameters.robot_front - parameters.robot_back) / 2.0;
        let body = RigidBodyBuilder::dynamic()
            .translation(to_rapier(robot_to_field.x(), robot_to_field.y()))
            .rotation(robot_to_field.theta() as f32)
            .can_sleep(false);
        let footprint = ColliderBuilder::cuboid(half_length as f32, parameters.robot_half_width as f32)
            .translation(to_rapier(centre, 0.0))
            .mass(parameters.robot_mass as f32)
            .restitution(parameters.robot_restitution as f32)
            .friction(parameters.friction as f32);
        let (handle, _) = self.world.insert(body, footprint);
        self.robots.push(handle);
    }

    /// The constants in use.
    pub fn parameters(&self) -> &PhysicsParameters {
        &self.parameters
    }

    /// Where the ball is (under the holder's chin while it is held).
    pub fn ball_position(&self) -> Point2<FieldFrame> {
        if let Some((holder, _)) = self.holder {
            return self.under_chin(holder);
        }
        let at = self.world.bodies[self.ball].translation();
        Point2::new(f64::from(at.x), f64::from(at.y))
    }

    /// How fast the ball rolls, m/s (none while it is held).
    pub fn ball_velocity(&self) -> Vector2<FieldFrame> {
        if self.holder.is_some() {
            return Vector2::zeros();
        }
        let velocity = self.world.bodies[self.ball].linvel();
        Vector2::new(f64::from(velocity.x), f64::from(velocity.y))
    }

    /// Puts the ball at `position`, rolling at `velocity` (out of any robot's hold).
    pub fn set_ball(&mut self, position: Point2<FieldFrame>, velocity: Vector2<FieldFrame>) {
        self.let_go();
        let ball = &mut self.world.bodies[self.ball];
        ball.set_translation(to_rapier(position.x, position.y), true);
        ball.set_linvel(to_rapier(velocity.x, velocity.y), true);
    }

    /// How many robots there are.
    pub fn robot_count(&self) -> usize {
        self.robots.len()
    }

    /// Where robot `index` is.
    pub fn robot_pose(&self, index: usize) -> Isometry2<Robot, FieldFrame> {
        let body = &self.world.bodies[self.robots[index]];
        let at = body.translation();
        Isometry2::new(f64::from(at.x), f64::from(at.y), f64::from(body.rotation().angle()))
    }

    /// Where the ball sits when robot `index` holds it: touching its front, straight ahead.
    fn under_chin_in_robot(&self) -> Point2<Robot> {
        Point2::new(self.parameters.robot_front + self.ball_radius, 0.0)
    }

    /// [`Self::under_chin_in_robot`] of robot `index`, in the field.
    fn under_chin(&self, index: usize) -> Point2<FieldFrame> {
        self.robot_pose(index) * self.under_chin_in_robot()
    }

    /// The robot holding the ball, if one is.
    pub fn holder(&self) -> Option<usize> {
        self.holder.map(|(holder, _)| holder)
    }

    /// Robot `index`'s trap closes: when the ball is within the trap's reach of the place under its
    /// chin (and no one else holds it), the robot holds it from now on. True when it caught the ball.
    pub fn catch(&mut self, index: usize) -> bool {
        if self.holder.is_some() || self.ball_position().distance(&self.under_chin(index)) > self.parameters.trap_reach
        {
            return false;
        }
        self.world.bodies[self.ball].set_enabled(false);
        let chin = self.under_chin_in_robot();
        let shape = ball_collider(self.ball_radius, &self.parameters).translation(to_rapier(chin.x, chin.y));
        let attached = self.world.insert_collider(shape, Some(self.robots[index]));
        self.holder = Some((index, attached));
        true
    }

    /// The holder, if any, lets the ball go where it is, still.
    pub fn let_go(&mut self) {
        let Some((holder, attached)) = self.holder else { return };
        let at = self.under_chin(holder);
        self.world.remove_collider(attached);
        self.holder = None;
        let ball = &mut self.world.bodies[self.ball];
        ball.set_enabled(true);
        ball.set_translation(to_rapier(at.x, at.y), true);
        ball.set_linvel(RapierVector::ZERO, true);
    }

    /// Puts robot `index` at `robot_to_field`, standing still (a ball it holds stays where it was).
    pub fn place_robot(&mut self, index: usize, robot_to_field: &Isometry2<Robot, FieldFrame>) {
        if self.holder() == Some(index) {
            self.let_go();
        }
        let body = &mut self.world.bodies[self.robots[index]];
        body.set_translation(to_rapier(robot_to_field.x(), robot_to_field.y()), true);
        body.set_rotation(Rotation::new(robot_to_field.theta() as f32), true);
        body.set_linvel(RapierVector::ZERO, true);
        body.set_angvel(0.0, true);
    }

    /// Drives robot `index` towards `target` for the next step: the velocity that reaches it in one
    /// step, which contacts may then cut short (a wall, another robot, the ball).
    pub fn drive_robot(&mut self, index: usize, target: &Isometry2<Robot, FieldFrame>) {
        let now = self.robot_pose(index);
        let velocity = (target.origin() - now.origin()) / self.step_time;
        let turn = angle_difference(target.theta(), now.theta()) / self.step_time;
        let body = &mut self.world.bodies[self.robots[index]];
        body.set_linvel(to_rapier(velocity.x, velocity.y), true);
        body.set_angvel(turn as f32, true);
    }

    /// A kick's strike by robot `index`: when one of its striking parts meets the ball, or it holds
    /// the ball, the ball leaves in the strike's direction at its speed (out of any hold). True
    /// when it met the ball.
    pub fn strike(&mut self, index: usize, contact: &StrikeContact) -> bool {
        let robot_to_field = self.robot_pose(index);
        let ball_in_robot = robot_to_field.inverse_transform(self.ball_position());
        let reach = self.parameters.strike_reach;
        let meets = contact.points_in_robot.iter().any(|point| point.distance(&ball_in_robot) <= reach);
        if !meets && self.holder() != Some(index) {
            return false;
        }
        let heading = robot_to_field.theta() + contact.direction;
        let velocity = Vector2::new(heading.cos(), heading.sin()) * contact.speed;
        self.set_ball(self.ball_position(), velocity);
        true
    }

    /// One step: contacts and motion, then the carpet's rolling friction on the ball; robots stop
    /// at the end of it (they move only as driven).
    pub fn step(&mut self) {
        self.world.step();
        let slowing = (self.parameters.ball_rolling_deceleration * self.step_time) as f32;
        let ball = &mut self.world.bodies[self.ball];
        let velocity = ball.linvel();
        let speed = velocity.length();
        let slower = if speed > slowing { velocity * ((speed - slowing) / speed) } else { RapierVector::ZERO };
        ball.set_linvel(slower, true);
        for &robot in &self.robots {
            let body = &mut self.world.bodies[robot];
            body.set_linvel(RapierVector::ZERO, true);
            body.set_angvel(0.0, true);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The match's step: two 8 ms motion frames.
    const STEP: f64 = 0.016;

    fn physics(ball: (f64, f64), robots: &[Isometry2<Robot, FieldFrame>]) -> FieldPhysics {
        let parameters = PhysicsParameters::default();
        assert_eq!(parameters.step_time(0.008), STEP);
        FieldPhysics::new(&Field::default(), parameters, Point2::new(ball.0, ball.1), robots, STEP)
    }

    fn run(physics: &mut FieldPhysics, seconds: f64) {
        for _ in 0..(seconds / STEP).round() as usize {
            physics.step();
        }
    }

    #[test]
    fn a_ball_kicked_at_one_and_a_half_metres_a_second_rolls_about_three_metres() {
        let mut physics = physics((-1.5, 0.8), &[]);
        physics.set_ball(Point2::new(-1.5, 0.8), Vector2::new(1.5, 0.0));
        run(&mut physics, 6.0);
        let rolled = physics.ball_position().x + 1.5;
        assert!((rolled - 3.0).abs() < 0.05, "{rolled}");
        assert_eq!(physics.ball_velocity().norm(), 0.0);
    }

    #[test]
    fn a_ball_kicked_into_a_wall_bounces_back_into_the_field() {
        let field = Field::default();
        let mut physics = physics((0.0, 1.0), &[]);
        physics.set_ball(Point2::new(0.0, 1.0), Vector2::new(0.3, 1.5));
        run(&mut physics, 0.5);
        let velocity = physics.ball_velocity();
        assert!(velocity.y < -0.5 && velocity.x > 0.0, "{velocity:?}");
        run(&mut physics, 3.0);
        let at = physics.ball_position();
        assert!(field.contains(at.x, at.y) && at.y < 1.0, "{at:?}");
    }

    #[test]
    fn a_ball_rolled_into_a_goal_goes_in_and_bounces_off_its_back() {
        let field = Field::default();
        let mut physics = physics((1.8, 0.1), &[]);
        physics.set_ball(Point2::new(1.8, 0.1), Vector2::new(2.0, 0.0));
        let (mut went_in, mut deepest) = (false, f64::NEG_INFINITY);
        for _ in 0..500 {
            physics.step();
            let at = physics.ball_position();
            went_in |= field.goal_containing(at.x, at.y) == Some(cmpack_field::GoalEnd::Attacked);
            deepest = deepest.max(at.x);
        }
        assert!(went_in);
        assert!(deepest < field.half_length() + field.goals.depth, "through the back at {deepest}");
        assert!(physics.ball_position().x < field.half_length() + field.goals.depth - field.ball.radius() + 1e-3);
    }

    #[test]
    fn robots_stop_at_walls_and_push_each_other() {
        let field = Field::default();
        let start = Isometry2::new(0.0, 1.2, std::f64::consts::FRAC_PI_2);
        let mut physics =
            physics((-1.0, -1.0), &[start, Isometry2::new(-0.6, 0.0, 0.0), Isometry2::new(-0.3, 0.0, 0.0)]);
        for step in 0..200 {
            let onwards = Isometry2::new(0.0, 1.2 + 0.002 * f64::from(step), std::f64::consts::FRAC_PI_2);
            physics.drive_robot(0, &onwards);
            let pushing = physics.robot_pose(1) * Isometry2::new(0.0016, 0.0, 0.0);
            physics.drive_robot(1, &pushing);
            physics.step();
        }
        let at_wall = physics.robot_pose(0);
        assert!(at_wall.y() < field.half_width() && at_wall.y() > 1.3, "{at_wall:?}");
        assert!(physics.robot_pose(2).x() > -0.25, "the robot in front was pushed: {:?}", physics.robot_pose(2));
    }
}
