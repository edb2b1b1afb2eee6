//! The physics' constants, with defaults; `config/sim/physics.toml` writes them out.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use serde::{Deserialize, Serialize};

/// Constants of the ball, the robots' bodies and the walls (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PhysicsParameters {
    /// The ball's mass, kilograms.
    pub ball_mass: f64,
    /// The carpet slows a rolling ball by this much, m/s^2 (rolling friction: a ball kicked at
    /// 1.5 m/s stops after 1.5^2 / (2 * 0.375) = 3 m).
    pub ball_rolling_deceleration: f64,
    /// How much of its speed the ball keeps across a wall or a goal (restitution).
    pub ball_restitution: f64,
    /// A robot's mass, kilograms.
    pub robot_mass: f64,
    /// A robot's footprint ahead of its robot frame's origin (the neck), metres: head and front paws.
    pub robot_front: f64,
    /// A robot's footprint behind the neck, metres: body and hind legs.
    pub robot_back: f64,
    /// Half a robot's footprint's width, metres.
    pub robot_half_width: f64,
    /// How much of its speed the ball keeps across a robot.
    pub robot_restitution: f64,
    /// Friction between bodies.
    pub friction: f64,
    /// A kick's striking part meets the ball when the ball's centre is this close to it, metres
    /// (the ball's radius, a paw's, and the slack of a swing that passes close by).
    pub strike_reach: f64,
    /// A trap closes on the ball when the ball's centre is this close to the place under the chin
    /// (the ball touching the robot's front, straight ahead), metres.
    pub trap_reach: f64,
    /// A held ball stays held while the head's tilt is at most this, radians (the head pressed down
    /// on it); a head raised higher lets it go.
    pub hold_max_tilt: f64,
    /// The physics steps once every this many motion frames (8 ms each): robots and ball move
    /// together at this period (2: 16 ms, 62.5 Hz; a ball at 2.5 m/s moves 4 cm a step, less
    /// than its radius, so it cannot pass through a wall).
    pub motion_frames_per_step: u32,
    /// The contact solver's iterations a step (the engine's velocity iterations; more make a
    /// scrum of robots stiffer, at a cost in time).
    pub solver_iterations: u32,
}

impl Default for PhysicsParameters {
    fn default() -> Self {
        Self {
            ball_mass: 0.05,
            ball_rolling_deceleration: 0.375,
            ball_restitution: 0.6,
            robot_mass: 1.4,
            robot_front: 0.06,
            robot_back: 0.2,
            robot_half_width: 0.075,
            robot_restitution: 0.3,
            friction: 0.3,
            strike_reach: 0.1,
            trap_reach: 0.06,
            hold_max_tilt: -1.0,
            motion_frames_per_step: 2,
            solver_iterations: 2,
        }
    }
}

impl PhysicsParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Masses and sizes positive, the deceleration and friction zero or more, restitutions fractions.
    pub fn validate(&self) -> Result<(), InvalidField> {
        for (field, value) in [
            ("ball_mass", self.ball_mass),
            ("robot_mass", self.robot_mass),
            ("robot_back", self.robot_back),
            ("robot_half_width", self.robot_half_width),
            ("strike_reach", self.strike_reach),
            ("trap_reach", self.trap_reach),
        ] {
            checks::positive(field, value)?;
        }
        checks::non_negative("ball_rolling_deceleration", self.ball_rolling_deceleration)?;
        checks::non_negative("robot_front", self.robot_front)?;
        checks::non_negative("friction", self.friction)?;
        checks::fraction("ball_restitution", self.ball_restitution)?;
        checks::fraction("robot_restitution", self.robot_restitution)?;
        checks::finite("hold_max_tilt", self.hold_max_tilt)?;
        for (field, value) in
            [("motion_frames_per_step", self.motion_frames_per_step), ("solver_iterations", self.solver_iterations)]
        {
            if value == 0 {
                return Err(InvalidField::new(field, "must be at least 1"));
            }
        }
        Ok(())
    }

    /// The physics step, seconds, for motion frames of `motion_frame` seconds.
    pub fn step_time(&self, motion_frame: f64) -> f64 {
        motion_frame * f64::from(self.motion_frames_per_step)
    }

    /// How far a ball rolling at `speed` goes before it stops, metres.
    pub fn rolling_distance(&self, speed: f64) -> f64 {
        if self.ball_rolling_deceleration > 0.0 {
            speed * speed / (2.0 * self.ball_rolling_deceleration)
        } else {
            f64::INFINITY
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ball_kicked_at_one_and_a_half_metres_a_second_rolls_three_metres_and_the_file_holds_the_defaults() {
        assert!((PhysicsParameters::default().rolling_distance(1.5) - 3.0).abs() < 1e-12);
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/sim/physics.toml");
        assert_eq!(PhysicsParameters::from_toml_file(&path).unwrap(), PhysicsParameters::default());
        let bouncy = PhysicsParameters { ball_restitution: 1.5, ..PhysicsParameters::default() };
        assert_eq!(bouncy.validate().unwrap_err().field, "ball_restitution");
        let never = PhysicsParameters { motion_frames_per_step: 0, ..PhysicsParameters::default() };
        assert_eq!(never.validate().unwrap_err().field, "motion_frames_per_step");
        assert_eq!(PhysicsParameters::default().step_time(0.008), 0.016);
    }
}
