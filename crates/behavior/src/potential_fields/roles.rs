//! The supporters' potentials: each role sums the terms the report gives it (4.3). The offensive
//! supporter: walls, ball distance, teammates, forward bias, ball corridor and side bias. The
//! defensive supporter: walls, teammates, defensive bias and block goal.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;

use super::descent::{Descent, descend};
use super::{PotentialParameters, PotentialScene};

/// Which supporter a potential is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SupporterRole {
    /// Ahead of the ball, across the field from the attacker, beside the shot's path.
    Offensive,
    /// Between the ball and the own goal, near the own goal.
    Defensive,
}

impl SupporterRole {
    /// Both roles.
    pub const ALL: [SupporterRole; 2] = [SupporterRole::Offensive, SupporterRole::Defensive];

    /// The role's name (`offensive`, `defensive`).
    pub fn name(self) -> &'static str {
        match self {
            SupporterRole::Offensive => "offensive",
            SupporterRole::Defensive => "defensive",
        }
    }

    /// The role of that name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|role| role.name() == name)
    }
}

/// One supporter's potential over one scene.
#[derive(Debug, Clone, Copy)]
pub struct SupporterPotential<'a> {
    /// Whose potential.
    pub role: SupporterRole,
    /// The terms' constants and the descent's.
    pub parameters: &'a PotentialParameters,
    /// Where everything is.
    pub scene: &'a PotentialScene,
}

impl SupporterPotential<'_> {
    /// The potential at `point` (field frame): the sum of the role's terms.
    pub fn at(&self, point: Point2<FieldFrame>) -> f64 {
        let (terms, scene) = (self.parameters, self.scene);
        let shared = terms.wall.potential(point, scene) + terms.teammate.potential(point, scene);
        match self.role {
            SupporterRole::Offensive => {
                shared
                    + terms.ball.potential(point, scene)
                    + terms.forward_bias.potential(point, scene)
                    + terms.ball_corridor.potential(point, scene)
                    + terms.side_bias.potential(point, scene)
            }
            SupporterRole::Defensive => {
                shared + terms.defensive_bias.potential(point, scene) + terms.block_goal.potential(point, scene)
            }
        }
    }

    /// Walks down the potential from `start` to a local minimum (or the iteration limit).
    pub fn descend_from(&self, start: Point2<FieldFrame>) -> Descent {
        descend(|point| self.at(point), start, &self.parameters.descent)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_field::Field;

    fn scene() -> PotentialScene {
        let field = Field::default();
        PotentialScene::new(&field, Point2::new(0.5, 0.6), Some(Point2::new(0.4, 0.6)), vec![Point2::new(-1.0, -0.5)])
            .unwrap()
    }

    #[test]
    fn each_role_sums_its_own_terms() {
        let (parameters, scene) = (PotentialParameters::default(), scene());
        for point in [Point2::new(0.0, 0.0), Point2::new(1.2, -0.3), Point2::new(-1.1, -0.4), Point2::new(2.1, 1.3)] {
            let wall = parameters.wall.potential(point, &scene);
            let teammate = parameters.teammate.potential(point, &scene);
            let offensive = wall
                + teammate
                + parameters.ball.potential(point, &scene)
                + parameters.forward_bias.potential(point, &scene)
                + parameters.ball_corridor.potential(point, &scene)
                + parameters.side_bias.potential(point, &scene);
            let defensive = wall
                + teammate
                + parameters.defensive_bias.potential(point, &scene)
                + parameters.block_goal.potential(point, &scene);
            let of = |role| SupporterPotential { role, parameters: &parameters, scene: &scene }.at(point);
            assert!((of(SupporterRole::Offensive) - offensive).abs() < 1e-12);
            assert!((of(SupporterRole::Defensive) - defensive).abs() < 1e-12);
        }
    }

    #[test]
    fn a_term_one_role_does_not_use_leaves_its_potential_alone() {
        let scene = scene();
        let defaults = PotentialParameters::default();
        let mut other = defaults;
        other.block_goal.slope *= 3.0;
        other.defensive_bias.slope *= 3.0;
        let point = Point2::new(0.9, -0.4);
        let offensive = |parameters| SupporterPotential { role: SupporterRole::Offensive, parameters, scene: &scene };
        assert_eq!(offensive(&defaults).at(point), offensive(&other).at(point));
        let mut other = defaults;
        other.side_bias.slope *= 3.0;
        other.ball.slope *= 3.0;
        other.ball_corridor.slope *= 3.0;
        other.forward_bias.slope *= 3.0;
        let defensive = |parameters| SupporterPotential { role: SupporterRole::Defensive, parameters, scene: &scene };
        assert_eq!(defensive(&defaults).at(point), defensive(&other).at(point));
        assert_eq!(SupporterRole::from_name("defensive"), Some(SupporterRole::Defensive));
        assert_eq!(SupporterRole::from_name("goalie"), None);
    }
}
