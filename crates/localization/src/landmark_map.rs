//! The landmarks a robot localizes from, where they stand in the field frame, looked up by name.

use cmpack_field::{Field, LandmarkKind};
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;

/// Index of a landmark in a [`LandmarkMap`].
pub type LandmarkId = usize;

/// One landmark of the map.
#[derive(Debug, Clone, PartialEq)]
pub struct MapLandmark {
    /// Its name, as observation logs write it (`attacked-left`, `defended-goal-right-edge` ...).
    pub name: String,
    /// A marker or a goal edge.
    pub kind: LandmarkKind,
    /// Where it stands on the ground, field frame, metres.
    pub position: Point2<FieldFrame>,
}

/// The known landmarks: the field's six markers and four goal edges, in the field's order.
#[derive(Debug, Clone, PartialEq)]
pub struct LandmarkMap {
    landmarks: Vec<MapLandmark>,
}

impl LandmarkMap {
    /// The landmarks of `field` ([`Field::landmarks`]), ids in their order.
    pub fn from_field(field: &Field) -> Self {
        let landmarks = field
            .landmarks()
            .into_iter()
            .map(|landmark| MapLandmark {
                name: landmark.name,
                kind: landmark.kind,
                position: Point2::new(landmark.x, landmark.y),
            })
            .collect();
        Self { landmarks }
    }

    /// The landmark with this id, if there is one.
    pub fn get(&self, id: LandmarkId) -> Option<&MapLandmark> {
        self.landmarks.get(id)
    }

    /// The id of the landmark called `name`.
    pub fn find(&self, name: &str) -> Option<LandmarkId> {
        self.landmarks.iter().position(|landmark| landmark.name == name)
    }

    /// Every landmark with its id.
    pub fn iter(&self) -> impl Iterator<Item = (LandmarkId, &MapLandmark)> {
        self.landmarks.iter().enumerate()
    }

    /// The names of all landmarks, in id order, for messages.
    pub fn names(&self) -> Vec<&str> {
        self.landmarks.iter().map(|landmark| landmark.name.as_str()).collect()
    }

    /// How many landmarks there are.
    pub fn len(&self) -> usize {
        self.landmarks.len()
    }

    /// True when the map holds no landmark.
    pub fn is_empty(&self) -> bool {
        self.landmarks.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_field_gives_six_markers_and_four_goal_edges_by_name() {
        let map = LandmarkMap::from_field(&Field::default());
        assert_eq!(map.len(), 10);
        let id = map.find("attacked-goal-left-edge").unwrap();
        assert_eq!(map.get(id).unwrap().position, Point2::new(2.2, 0.3));
        assert_eq!(map.get(id).unwrap().kind, LandmarkKind::GoalLeftEdge);
        assert_eq!(map.find("halfway-left"), Some(2));
        assert_eq!(map.find("nowhere"), None);
        assert!(map.names().contains(&"defended-right"));
    }
}
