//! The evaluation's random walk: the robot heads for random waypoints on the carpet at random
//! speeds, mostly facing where it goes, sometimes walking there sideways or backwards. It steers
//! by the true pose: what is measured is the localization, not the walking.

use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2, angle_difference};
use cmpack_motion::BodyVelocity;
use rand::{Rng, RngExt};

use crate::localization_eval::LocalizationEvalParameters;

/// The walker's current leg of the walk.
#[derive(Debug, Clone, PartialEq)]
pub struct WaypointWalk {
    waypoint: Point2<FieldFrame>,
    speed: f64,
    facing_offset: f64,
}

impl WaypointWalk {
    /// A first leg, to a random waypoint (the centre spot when the margin leaves no room).
    pub fn new<R: Rng + ?Sized>(field: &Field, parameters: &LocalizationEvalParameters, rng: &mut R) -> Self {
        let mut walk = Self { waypoint: Point2::origin(), speed: parameters.min_speed, facing_offset: 0.0 };
        walk.next_leg(field, parameters, rng);
        walk
    }

    /// Where the robot is heading.
    pub fn waypoint(&self) -> Point2<FieldFrame> {
        self.waypoint
    }

    fn next_leg<R: Rng + ?Sized>(&mut self, field: &Field, parameters: &LocalizationEvalParameters, rng: &mut R) {
        if let Some(place) = random_place(field, parameters.field_margin, rng) {
            self.waypoint = place;
        }
        self.speed = rng.random_range(parameters.min_speed..=parameters.max_speed);
        self.facing_offset = if rng.random_bool(parameters.sideways_fraction) {
            [std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2, std::f64::consts::PI][rng.random_range(0..3)]
        } else {
            0.0
        };
    }

    /// The walk request for a robot truly at `robot_to_field`; a reached waypoint gives way to a new one.
    pub fn command<R: Rng + ?Sized>(
        &mut self,
        robot_to_field: &Isometry2<Robot, FieldFrame>,
        field: &Field,
        parameters: &LocalizationEvalParameters,
        rng: &mut R,
    ) -> BodyVelocity {
        if robot_to_field.origin().distance(&self.waypoint) < parameters.waypoint_radius {
            self.next_leg(field, parameters, rng);
        }
        let towards = robot_to_field.inverse_transform(self.waypoint).coords();
        let Some(direction) = towards.try_normalize(1e-9) else { return BodyVelocity::ZERO };
        let velocity = direction * self.speed;
        let turn = parameters.turn_gain * angle_difference(direction.angle(), self.facing_offset);
        BodyVelocity::new(velocity.x, velocity.y, turn)
    }
}

/// How many random points [`random_place`] tries before it gives up.
pub const PLACE_TRIES: usize = 10_000;

/// A random point on the carpet at least `margin` inside its edges and cut corners, or `None` when
/// [`PLACE_TRIES`] tries found none (the margin leaves no room).
pub fn random_place<R: Rng + ?Sized>(field: &Field, margin: f64, rng: &mut R) -> Option<Point2<FieldFrame>> {
    let (half_length, half_width) = (field.half_length() - margin, field.half_width() - margin);
    if half_length < 0.0 || half_width < 0.0 {
        return None;
    }
    let corner_reach = field.half_length() + field.half_width() - field.carpet.corner_cut - margin * 2f64.sqrt();
    (0..PLACE_TRIES).find_map(|_| {
        let x = rng.random_range(-half_length..=half_length);
        let y = rng.random_range(-half_width..=half_width);
        (x.abs() + y.abs() <= corner_reach).then(|| Point2::new(x, y))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_pcg::Pcg64Mcg;

    #[test]
    fn the_walk_heads_for_its_waypoint_and_places_stay_on_the_carpet() {
        let (field, parameters) = (Field::default(), LocalizationEvalParameters::default());
        let mut rng = Pcg64Mcg::seed_from_u64(5);
        for _ in 0..500 {
            let place = random_place(&field, parameters.field_margin, &mut rng).unwrap();
            assert!(field.contains(place.x, place.y));
        }
        assert_eq!(random_place(&field, 1.5, &mut rng), None, "no room 1.5 m inside a 2.9 m wide carpet");
        let mut walk = WaypointWalk::new(&field, &parameters, &mut rng);
        walk.facing_offset = 0.0;
        let waypoint = walk.waypoint();
        let facing_away = Isometry2::from_origin_and_heading(
            waypoint + cmpack_geometry::Vector2::new(-1.0, 0.0),
            std::f64::consts::PI,
        );
        let request = walk.command(&facing_away, &field, &parameters, &mut rng);
        assert!(request.forward < 0.0, "the waypoint is behind: {request:?}");
        assert!(request.turn.abs() > 1.0, "it turns round: {request:?}");
    }
}
