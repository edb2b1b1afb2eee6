//! Which landmark each percept is: a marker by its band order, a goal edge by the goal's colour
//! and the side it is seen on, so that a frame's percepts become landmark observations.

use cmpack_field::{Field, FieldColor, GoalEnd};
use cmpack_localization::{LandmarkId, LandmarkMap, LandmarkObservation};
use cmpack_vision::objects::{Percepts, VisualObject};

/// The landmark ids of the percepts the vision can report, for one field.
#[derive(Debug, Clone, PartialEq)]
pub struct PerceptLandmarks {
    /// The landmark of each of the field's markers, by marker index.
    marker_landmarks: Vec<Option<LandmarkId>>,
    /// Each goal's colour with the landmarks of its left and right edges (seen from the field).
    goal_edge_landmarks: Vec<(FieldColor, [Option<LandmarkId>; 2])>,
}

impl PerceptLandmarks {
    /// The percepts' landmarks on `field`, whose landmark ids `map` holds.
    pub fn new(field: &Field, map: &LandmarkMap) -> Self {
        let marker_landmarks = field.markers.iter().map(|marker| map.find(&marker.name)).collect();
        let goal_edge_landmarks = GoalEnd::BOTH
            .iter()
            .map(|&end| {
                let edge = |side: &str| map.find(&format!("{}-goal-{side}-edge", end.name()));
                (field.goal_colour(end), [edge("left"), edge("right")])
            })
            .collect();
        Self { marker_landmarks, goal_edge_landmarks }
    }

    /// The landmarks among `percepts`: identified markers and goal edges, each with the ground
    /// distance and bearing the vision measured from the robot-frame origin. A marker cut by the
    /// image's top or bottom gives its bearing only (its distance comes from where its bands'
    /// centres are, which the cut moves); one cut at a side is left out (its bearing moves too).
    pub fn observations(&self, percepts: &Percepts) -> Vec<LandmarkObservation> {
        let seen = |landmark: LandmarkId, object: &VisualObject| LandmarkObservation {
            landmark,
            range: Some(object.distance),
            bearing: object.bearing,
        };
        let markers = percepts.markers.iter().filter(|marker| !marker.cut_at_side).filter_map(|marker| {
            let landmark = (*self.marker_landmarks.get(marker.marker_index?)?)?;
            let observation = seen(landmark, &marker.object);
            Some(if marker.cut_at_top_or_bottom {
                LandmarkObservation { range: None, ..observation }
            } else {
                observation
            })
        });
        let edges = percepts.goals.iter().flat_map(|goal| {
            let landmarks =
                self.goal_edge_landmarks.iter().find(|(colour, _)| *colour == goal.color).map(|(_, ids)| *ids);
            [(&goal.left_edge, landmarks.and_then(|ids| ids[0])), (&goal.right_edge, landmarks.and_then(|ids| ids[1]))]
                .into_iter()
                .filter_map(move |(edge, landmark)| Some(seen(landmark?, edge.as_ref()?)))
        });
        markers.chain(edges).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::{Point2, Point3};
    use cmpack_vision::objects::{GoalCorners, GoalPercept, MarkerPercept};

    fn object(x: f64, y: f64) -> VisualObject {
        VisualObject::new(Point3::new(x, y, 0.0), 0.0, 0.0, 1.0, vec![])
    }

    fn marker(
        index: Option<usize>,
        object: VisualObject,
        cut_at_top_or_bottom: bool,
        cut_at_side: bool,
    ) -> MarkerPercept {
        MarkerPercept {
            top: FieldColor::Pink,
            bottom: FieldColor::Cyan,
            marker_index: index,
            object,
            cut_at_top_or_bottom,
            cut_at_side,
        }
    }

    #[test]
    fn markers_by_band_order_and_goal_edges_by_colour_become_named_landmarks() {
        let field = Field::default();
        let map = LandmarkMap::from_field(&field);
        let landmarks = PerceptLandmarks::new(&field, &map);
        let origin = Point2::origin();
        let percepts = Percepts {
            markers: vec![
                marker(Some(4), object(1.0, 1.0), false, false),
                marker(None, object(1.0, 0.0), false, false),
                marker(Some(0), object(1.0, 0.5), true, false),
                marker(Some(1), object(1.0, -0.5), false, true),
            ],
            goals: vec![GoalPercept {
                color: field.goal_colour(GoalEnd::Defended),
                center: Some(object(2.0, 0.0)),
                left_edge: Some(object(2.0, 0.3)),
                right_edge: None,
                corners: GoalCorners { a: origin, b: origin, c: origin, d: origin, corners: [origin; 4] },
            }],
            ..Percepts::default()
        };
        let observations = landmarks.observations(&percepts);
        assert_eq!(observations.len(), 3, "the unknown marker and the one cut at a side are left out");
        assert_eq!(map.get(observations[0].landmark).unwrap().name, field.markers[4].name);
        assert!((observations[0].range.unwrap() - 2f64.sqrt()).abs() < 1e-12);
        assert!((observations[0].bearing - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
        assert_eq!(map.get(observations[1].landmark).unwrap().name, field.markers[0].name);
        assert_eq!(observations[1].range, None, "cut at the top: a bearing only");
        assert_eq!(map.get(observations[2].landmark).unwrap().name, "defended-goal-left-edge");
    }
}
