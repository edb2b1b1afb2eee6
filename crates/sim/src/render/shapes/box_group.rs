//! Boxes that stand close together (the parts of a robot) behind one outline box, so a ray that
//! misses the outline costs one test instead of one per part.

use super::{Bounds, Hit, OrientedBox, PixelRay};

/// Parts inside an outline box that holds them all.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxGroup {
    outline: OrientedBox,
    parts: Vec<OrientedBox>,
}

impl BoxGroup {
    /// A group; `outline` must hold every part.
    pub fn new(outline: OrientedBox, parts: Vec<OrientedBox>) -> Self {
        Self { outline, parts }
    }

    /// The parts.
    pub fn parts(&self) -> &[OrientedBox] {
        &self.parts
    }

    /// The nearest hit on any part nearer than `max_distance`.
    pub fn intersect(&self, ray: &PixelRay, max_distance: f64) -> Option<Hit> {
        if !self.outline.is_entered_by(ray, max_distance) {
            return None;
        }
        let mut best: Option<Hit> = None;
        for part in &self.parts {
            if let Some(hit) = part.intersect(ray, best.map_or(max_distance, |hit| hit.distance)) {
                best = Some(hit);
            }
        }
        best
    }

    /// The axis-aligned box around the outline.
    pub fn bounds(&self) -> Bounds {
        self.outline.bounds()
    }
}
