//! The landmarks localization uses: the six markers and the four goal edges, each with a stable id.

use serde::{Deserialize, Serialize};

use crate::{Field, GoalEnd};

/// What kind of thing a landmark is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LandmarkKind {
    /// A two-band marker; the position is its axis.
    Marker,
    /// A goal post, as seen from the field looking into that goal: left or right edge.
    GoalLeftEdge,
    /// See [`LandmarkKind::GoalLeftEdge`].
    GoalRightEdge,
}

/// A point on the ground plane that the robot can see and range to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Landmark {
    /// Stable id: markers first in the field's order (0..6 for the default field), then the
    /// attacked goal's left and right edges, then the defended goal's.
    pub id: u8,
    /// Human-readable name (`attacked-left` marker, `attacked-goal-left-edge` ...).
    pub name: String,
    /// Which kind.
    pub kind: LandmarkKind,
    /// Field-frame x, metres.
    pub x: f64,
    /// Field-frame y, metres.
    pub y: f64,
}

impl Field {
    /// The landmarks localization uses, with their ids.
    pub fn landmarks(&self) -> Vec<Landmark> {
        let mut landmarks: Vec<Landmark> = self
            .markers
            .iter()
            .map(|marker| Landmark {
                id: 0,
                name: marker.name.clone(),
                kind: LandmarkKind::Marker,
                x: marker.x,
                y: marker.y,
            })
            .collect();
        for end in GoalEnd::BOTH {
            let x = end.x_sign() * self.half_length();
            // Facing a goal from the field, its left post is on the viewer's left: +y at the +x end.
            let left_y = end.x_sign() * self.goals.width / 2.0;
            for (kind, side, y) in
                [(LandmarkKind::GoalLeftEdge, "left", left_y), (LandmarkKind::GoalRightEdge, "right", -left_y)]
            {
                landmarks.push(Landmark { id: 0, name: format!("{}-goal-{side}-edge", end.name()), kind, x, y });
            }
        }
        for (id, landmark) in landmarks.iter_mut().enumerate() {
            landmark.id = u8::try_from(id).unwrap_or(u8::MAX);
        }
        landmarks
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::FieldColor;

    #[test]
    fn the_default_field_has_six_markers_and_four_goal_edges_with_ids_in_order() {
        let landmarks = Field::default().landmarks();
        assert_eq!(landmarks.len(), 10);
        for (index, landmark) in landmarks.iter().enumerate() {
            assert_eq!(usize::from(landmark.id), index);
        }
        assert_eq!(landmarks.iter().filter(|l| l.kind == LandmarkKind::Marker).count(), 6);
        let left = landmarks.iter().find(|l| l.name == "attacked-goal-left-edge").unwrap();
        assert_eq!((left.x, left.y), (2.2, 0.3));
        let left = landmarks.iter().find(|l| l.name == "defended-goal-left-edge").unwrap();
        assert_eq!((left.x, left.y), (-2.2, -0.3));
    }

    #[test]
    fn default_markers_stand_outside_the_side_walls_with_pink_on_top_on_the_left() {
        let field = Field::default();
        for marker in &field.markers {
            assert!((marker.y.abs() - 1.50).abs() < 1e-12, "{marker:?}");
            assert_eq!(marker.top == FieldColor::Pink, marker.y > 0.0, "{marker:?}");
            let other = if marker.top == FieldColor::Pink { marker.bottom } else { marker.top };
            let expected = match marker.x {
                x if x > 0.5 => FieldColor::Yellow,
                x if x < -0.5 => FieldColor::Cyan,
                _ => FieldColor::Green,
            };
            assert_eq!(other, expected, "{marker:?}");
        }
    }
}
