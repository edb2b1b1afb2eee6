//! The marker detector of the CMPack'02 report: pink paired with yellow, green or cyan among the
//! largest regions of each, judged by three filters, located by making the rays through the two
//! bands coplanar, and identified from which band is on top.

use cmpack_aibo::CameraModel;
use cmpack_field::{FieldColor, MarkerPlacement};
use cmpack_geometry::{Point2, Vector3};

use crate::low_level::segmenter::Segmentation;
use crate::low_level::sort::RegionId;
use crate::objects::marker_filters::{ray_spread_confidence, separation_confidence, similar_size_confidence};
use crate::objects::view_geometry::{bearing_of_pixel, elevation_of_pixel, locate_vertical_segment};
use crate::objects::{MarkerParameters, VisualObject};

/// The colours a marker pairs with pink.
pub const MARKER_PARTNER_COLOURS: [FieldColor; 3] = [FieldColor::Yellow, FieldColor::Green, FieldColor::Cyan];

/// One marker seen.
#[derive(Debug, Clone, PartialEq)]
pub struct MarkerPercept {
    /// The upper band's colour.
    pub top: FieldColor,
    /// The lower band's colour.
    pub bottom: FieldColor,
    /// Which of the field's markers has this band order, if one does.
    pub marker_index: Option<usize>,
    /// Where: the marker's axis at the height where the bands meet. Region ids: upper band, lower band.
    pub object: VisualObject,
    /// A band touches the top or bottom of the image: part of it may be out of view, which moves
    /// its centre and so the distance (the bearing stays sound).
    pub cut_at_top_or_bottom: bool,
    /// A band touches the left or right of the image: the bearing may be off by up to the marker's width.
    pub cut_at_side: bool,
}

/// The marker geometry the detector needs.
#[derive(Debug, Clone, PartialEq)]
pub struct MarkerDetector {
    /// The filters' constants.
    pub parameters: MarkerParameters,
    /// Height of one band, metres (the distance between the bands' centres).
    pub band_height: f64,
    /// The marker cylinder's radius, metres.
    pub radius: f64,
    /// The field's markers, to identify each percept.
    pub markers: Vec<MarkerPlacement>,
}

impl MarkerDetector {
    /// Every marker seen, the most confident pair for each band order, most confident first.
    pub fn detect(&self, segmentation: &Segmentation, camera: &CameraModel) -> Vec<MarkerPercept> {
        let mut found: Vec<MarkerPercept> = Vec::new();
        for pink in self.candidates(segmentation, FieldColor::Pink) {
            for partner_colour in MARKER_PARTNER_COLOURS {
                for partner in self.candidates(segmentation, partner_colour) {
                    let Some(percept) = self.judge(segmentation, camera, pink, partner) else { continue };
                    match found.iter_mut().find(|other| other.top == percept.top && other.bottom == percept.bottom) {
                        Some(other) if other.object.confidence >= percept.object.confidence => {}
                        Some(other) => *other = percept,
                        None => found.push(percept),
                    }
                }
            }
        }
        found.sort_by(|a, b| b.object.confidence.total_cmp(&a.object.confidence));
        found
    }

    fn candidates<'a>(
        &self,
        segmentation: &'a Segmentation,
        colour: FieldColor,
    ) -> impl Iterator<Item = RegionId> + 'a {
        let min_area = self.parameters.min_band_area;
        segmentation
            .region_ids_of(colour.index())
            .iter()
            .take(self.parameters.candidates)
            .copied()
            .filter(move |&id| segmentation.region(id).area >= min_area)
    }

    /// A pink region and a partner region judged as the two bands of one marker.
    pub fn judge(
        &self,
        segmentation: &Segmentation,
        camera: &CameraModel,
        pink: RegionId,
        partner: RegionId,
    ) -> Option<MarkerPercept> {
        let (pink_region, partner_region) = (segmentation.region(pink), segmentation.region(partner));
        let centroid = |id: RegionId| {
            let (x, y) = segmentation.region(id).centroid();
            Point2::new(x, y)
        };
        let (pink_centre, partner_centre) = (centroid(pink), centroid(partner));
        let pink_on_top = elevation_of_pixel(camera, &pink_centre) > elevation_of_pixel(camera, &partner_centre);
        let (top, bottom) = if pink_on_top { (pink, partner) } else { (partner, pink) };
        let (top_centre, bottom_centre) = (centroid(top), centroid(bottom));
        let spread = bearing_of_pixel(camera, &top_centre) - bearing_of_pixel(camera, &bottom_centre);
        let spread = cmpack_geometry::normalize_angle(spread);
        let confidence = ray_spread_confidence(spread, &self.parameters)
            * similar_size_confidence(pink_region, partner_region, &self.parameters)
            * separation_confidence(pink_region, partner_region, &self.parameters);
        if confidence < self.parameters.min_confidence {
            return None;
        }
        let bottom_band_centre = locate_vertical_segment(camera, &top_centre, &bottom_centre, self.band_height)?;
        let lens = camera.position_in_robot();
        let away =
            Vector3::new(bottom_band_centre.x - lens.x, bottom_band_centre.y - lens.y, 0.0).try_normalize(1e-12)?;
        let axis_where_bands_meet =
            bottom_band_centre + away * self.radius + Vector3::new(0.0, 0.0, self.band_height / 2.0);
        let (x1, x2) = (pink_region.x1.min(partner_region.x1), pink_region.x2.max(partner_region.x2));
        let middle_row = (top_centre.y + bottom_centre.y) / 2.0;
        let left_angle = bearing_of_pixel(camera, &Point2::new(f64::from(x1), middle_row));
        let right_angle = bearing_of_pixel(camera, &Point2::new(f64::from(x2) + 1.0, middle_row));
        let colour_of = |id: RegionId| FieldColor::from_index(segmentation.region(id).color);
        let (top_colour, bottom_colour) = (colour_of(top)?, colour_of(bottom)?);
        let (last_column, last_row) = (segmentation.width() as u16 - 1, segmentation.height() as u16 - 1);
        let bands = [pink_region, partner_region];
        Some(MarkerPercept {
            top: top_colour,
            bottom: bottom_colour,
            marker_index: self.markers.iter().position(|m| m.top == top_colour && m.bottom == bottom_colour),
            object: VisualObject::new(axis_where_bands_meet, left_angle, right_angle, confidence, vec![top, bottom]),
            cut_at_top_or_bottom: bands.iter().any(|band| band.y1 == 0 || band.y2 >= last_row),
            cut_at_side: bands.iter().any(|band| band.x1 == 0 || band.x2 >= last_column),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::{full_frame_camera, segmentation_drawn};
    use cmpack_field::default_markers;
    use cmpack_geometry::Point3;
    use cmpack_geometry::frames::Robot;

    fn detector() -> MarkerDetector {
        MarkerDetector {
            parameters: MarkerParameters::default(),
            band_height: 0.10,
            radius: 0.05,
            markers: default_markers(2.9, 0.05, FieldColor::Yellow, FieldColor::Cyan),
        }
    }

    /// The pixels of a marker at `axis` with its bands between heights 0.2 and 0.4, as its projected
    /// silhouette: upright rectangles 0.1 m wide, as seen by a level camera.
    fn marker_scene(camera: &CameraModel, axis: Point3<Robot>, top: FieldColor, bottom: FieldColor) -> Segmentation {
        let band = |low: f64, high: f64| {
            let side = Vector3::new(-axis.y, axis.x, 0.0).normalize() * 0.05;
            let corner_a = camera.project(&(Point3::new(axis.x, axis.y, high) + side)).unwrap();
            let corner_b = camera.project(&(Point3::new(axis.x, axis.y, low) - side)).unwrap();
            move |x: usize, y: usize| {
                let (u, v) = (x as f64 + 0.5, y as f64 + 0.5);
                u >= corner_a.x && u < corner_b.x && v >= corner_a.y && v < corner_b.y
            }
        };
        let (upper, lower) = (band(0.3, 0.4), band(0.2, 0.3));
        segmentation_drawn(176, 144, FieldColor::Background, &[(top, &upper), (bottom, &lower)])
    }

    #[test]
    fn a_marker_ahead_is_identified_by_its_band_order_and_located_on_its_axis() {
        let camera = full_frame_camera(cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE, 0.0, 0.0);
        let axis = Point3::new(1.5, 0.3, 0.3);
        let front = axis - Vector3::new(axis.x, axis.y, 0.0).normalize() * 0.05;
        for (top, bottom, index) in [(FieldColor::Pink, FieldColor::Green, 2), (FieldColor::Cyan, FieldColor::Pink, 5)]
        {
            let segmentation = marker_scene(&camera, front, top, bottom);
            let found = detector().detect(&segmentation, &camera);
            assert_eq!(found.len(), 1);
            assert_eq!((found[0].top, found[0].bottom, found[0].marker_index), (top, bottom, Some(index)));
            let object = &found[0].object;
            assert!(
                (object.distance - axis.x.hypot(axis.y)).abs() < 0.05 * axis.x.hypot(axis.y),
                "{}",
                object.distance
            );
            assert!((object.bearing - axis.y.atan2(axis.x)).abs() < 1f64.to_radians());
            assert!(object.confidence > 0.5, "{}", object.confidence);
            assert!(object.left_angle > object.bearing && object.bearing > object.right_angle);
        }
    }

    #[test]
    fn pink_and_yellow_far_apart_are_no_marker() {
        let camera = full_frame_camera(cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE, 0.0, 0.0);
        let segmentation = segmentation_drawn(
            176,
            144,
            FieldColor::Background,
            &[
                (FieldColor::Pink, &|x, y| (10..20).contains(&x) && (40..50).contains(&y)),
                (FieldColor::Yellow, &|x, y| (120..130).contains(&x) && (50..60).contains(&y)),
            ],
        );
        assert!(detector().detect(&segmentation, &camera).is_empty());
    }
}
