//! The frozen scene a supporter's potential is computed over: the ball, the primary attacker, the
//! other teammates and the field, in the field frame of the supporter's team (+x towards the goal
//! it attacks).

use cmpack_field::Field;
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use thiserror::Error;

use super::field_regions::{CarpetOutline, DefenceZone};

/// What a scene holds, for naming it in errors.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SceneObject {
    /// The ball.
    Ball,
    /// The primary attacker.
    Attacker,
    /// The teammate at this index (0-based) of the list given.
    Teammate(usize),
}

impl std::fmt::Display for SceneObject {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SceneObject::Ball => write!(formatter, "the ball"),
            SceneObject::Attacker => write!(formatter, "the attacker"),
            SceneObject::Teammate(index) => write!(formatter, "teammate {}", index + 1),
        }
    }
}

/// A scene that cannot be: something off the carpet or not a number.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{object} at ({x}, {y}) m is not on the carpet")]
pub struct SceneError {
    /// What is off the carpet.
    pub object: SceneObject,
    /// Its x, metres.
    pub x: f64,
    /// Its y, metres.
    pub y: f64,
}

/// Where everything is, field frame, metres.
#[derive(Debug, Clone, PartialEq)]
pub struct PotentialScene {
    ball: Point2<FieldFrame>,
    attacker: Option<Point2<FieldFrame>>,
    teammates: Vec<Point2<FieldFrame>>,
    carpet: CarpetOutline,
    defence_zone: DefenceZone,
}

impl PotentialScene {
    /// A scene on `field`; every point must be on its carpet.
    pub fn new(
        field: &Field,
        ball: Point2<FieldFrame>,
        attacker: Option<Point2<FieldFrame>>,
        teammates: Vec<Point2<FieldFrame>>,
    ) -> Result<Self, SceneError> {
        let placed = std::iter::once((SceneObject::Ball, ball))
            .chain(attacker.map(|attacker| (SceneObject::Attacker, attacker)))
            .chain(teammates.iter().enumerate().map(|(index, &teammate)| (SceneObject::Teammate(index), teammate)));
        for (object, point) in placed {
            if !field.contains(point.x, point.y) {
                return Err(SceneError { object, x: point.x, y: point.y });
            }
        }
        Ok(Self { ball, attacker, teammates, carpet: CarpetOutline::of(field), defence_zone: DefenceZone::of(field) })
    }

    /// The ball.
    pub fn ball(&self) -> Point2<FieldFrame> {
        self.ball
    }

    /// The primary attacker, if it is known.
    pub fn attacker(&self) -> Option<Point2<FieldFrame>> {
        self.attacker
    }

    /// Every robot the supporter keeps away from: the attacker, then the teammates.
    pub fn robots_to_avoid(&self) -> impl Iterator<Item = Point2<FieldFrame>> + '_ {
        self.attacker.into_iter().chain(self.teammates.iter().copied())
    }

    /// The carpet's walls.
    pub fn carpet(&self) -> &CarpetOutline {
        &self.carpet
    }

    /// The own team's defence zone.
    pub fn defence_zone(&self) -> &DefenceZone {
        &self.defence_zone
    }

    /// The centre of the attacked goal's line (+x), where the shot path ends.
    pub fn attacked_goal_centre(&self) -> Point2<FieldFrame> {
        Point2::new(self.carpet.half_length, 0.0)
    }

    /// The centre of the own goal's line (-x), where the path the defensive supporter blocks ends.
    pub fn own_goal_centre(&self) -> Point2<FieldFrame> {
        Point2::new(-self.carpet.half_length, 0.0)
    }
}

/// A scene on the default field with the ball at `(x, y)` and no robots, for the terms' tests.
#[cfg(test)]
pub fn ball_only_scene(x: f64, y: f64) -> PotentialScene {
    PotentialScene::new(&Field::default(), Point2::new(x, y), None, Vec::new()).expect("the ball is on the carpet")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn everything_must_be_on_the_carpet() {
        let field = Field::default();
        let scene = PotentialScene::new(&field, Point2::new(0.5, 0.2), Some(Point2::new(0.4, 0.2)), vec![]).unwrap();
        assert_eq!(scene.robots_to_avoid().count(), 1);
        assert_eq!(scene.own_goal_centre(), Point2::new(-2.2, 0.0));
        let off = PotentialScene::new(
            &field,
            Point2::new(0.0, 0.0),
            None,
            vec![Point2::new(0.0, 0.0), Point2::new(3.0, 0.0)],
        );
        let error = off.unwrap_err();
        assert_eq!(error.object, SceneObject::Teammate(1));
        assert_eq!(error.to_string(), "teammate 2 at (3, 0) m is not on the carpet");
        let not_a_number = PotentialScene::new(&field, Point2::new(f64::NAN, 0.0), None, vec![]);
        assert_eq!(not_a_number.unwrap_err().object, SceneObject::Ball);
    }
}
