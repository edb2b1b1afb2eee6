//! The things in a scene that the truth speaks of, each with an id that the object map stores per pixel.

use cmpack_field::{FieldColor, GoalEnd};
use cmpack_geometry::Point3;
use cmpack_geometry::frames::Field;
use serde::Serialize;

/// Index of an object in [`SceneObjects`]; the object map holds one per pixel.
pub type ObjectId = u16;

/// What an object is.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum ObjectKind {
    /// Nothing was hit: the room above.
    Sky,
    /// The floor beyond the walls.
    OuterFloor,
    /// The carpet (and the goals' floors).
    Carpet,
    /// All painted lines.
    Lines,
    /// All field walls.
    Walls,
    /// A goal's coloured walls.
    Goal {
        /// Which goal.
        end: GoalEnd,
    },
    /// One colour band of a marker.
    MarkerBand {
        /// Index of the marker in the field's list (its landmark id).
        marker: usize,
        /// True for the upper band.
        top: bool,
    },
    /// A marker's white base.
    MarkerBase {
        /// Index of the marker in the field's list.
        marker: usize,
    },
    /// The ball.
    Ball,
    /// A robot's uniform patches.
    RobotUniform {
        /// Index of the robot in the scene's list.
        robot: usize,
    },
    /// The rest of a robot.
    RobotBody {
        /// Index of the robot in the scene's list.
        robot: usize,
    },
}

/// One object: what it is, its colour class, a name and, for compact things, a reference point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneObject {
    /// Its id, the value in the object map.
    pub id: ObjectId,
    /// Human-readable name (`ball`, `marker attacked-left top band` ...).
    pub name: String,
    /// What it is.
    #[serde(flatten)]
    pub kind: ObjectKind,
    /// Colour class of its pixels.
    pub class: FieldColor,
    /// Reference point in the field frame, metres: the ball's centre, a band's axis point at
    /// mid-height, a goal's mouth centre at mid-height, a robot's pose point on the ground. `None`
    /// for extended things (carpet, walls, lines, sky).
    #[serde(skip)]
    pub point_in_field: Option<Point3<Field>>,
}

/// The objects of one scene, indexed by [`ObjectId`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SceneObjects {
    objects: Vec<SceneObject>,
}

/// Ids of the objects every scene has, in the order [`SceneObjects::with_field_surfaces`] adds them.
pub mod fixed_ids {
    use super::ObjectId;
    /// The room above.
    pub const SKY: ObjectId = 0;
    /// Floor beyond the walls.
    pub const OUTER_FLOOR: ObjectId = 1;
    /// Carpet.
    pub const CARPET: ObjectId = 2;
    /// Painted lines.
    pub const LINES: ObjectId = 3;
    /// Field walls.
    pub const WALLS: ObjectId = 4;
}

impl SceneObjects {
    /// The objects every scene has: sky, outer floor, carpet, lines, walls (ids as in [`fixed_ids`]).
    pub fn with_field_surfaces() -> Self {
        let mut objects = Self::default();
        objects.add("sky", ObjectKind::Sky, FieldColor::Background, None);
        objects.add("outer floor", ObjectKind::OuterFloor, FieldColor::Background, None);
        objects.add("carpet", ObjectKind::Carpet, FieldColor::Green, None);
        objects.add("lines", ObjectKind::Lines, FieldColor::White, None);
        objects.add("walls", ObjectKind::Walls, FieldColor::White, None);
        objects
    }

    /// Adds an object and returns its id.
    pub fn add(
        &mut self,
        name: &str,
        kind: ObjectKind,
        class: FieldColor,
        point_in_field: Option<Point3<Field>>,
    ) -> ObjectId {
        let id = ObjectId::try_from(self.objects.len()).unwrap_or(ObjectId::MAX);
        self.objects.push(SceneObject { id, name: name.to_owned(), kind, class, point_in_field });
        id
    }

    /// The object with this id.
    pub fn get(&self, id: ObjectId) -> Option<&SceneObject> {
        self.objects.get(usize::from(id))
    }

    /// All objects, in id order.
    pub fn iter(&self) -> impl Iterator<Item = &SceneObject> {
        self.objects.iter()
    }

    /// Number of objects.
    pub fn len(&self) -> usize {
        self.objects.len()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.objects.is_empty()
    }
}
