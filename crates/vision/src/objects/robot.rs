//! The robot detector of the CMPack'02 report: each team's uniform patches merged into robots,
//! each located along the bearing of its pixels at the distance its pixel count implies.

use cmpack_aibo::CameraModel;
use cmpack_field::FieldColor;
use cmpack_geometry::{Point2, Point3};

use crate::low_level::segmenter::Segmentation;
use crate::low_level::sort::RegionId;
use crate::objects::robot_merge::group_patches;
use crate::objects::view_geometry::bearing_of_pixel;
use crate::objects::{RobotParameters, VisualObject};

/// The two teams' uniform colours.
pub const UNIFORM_COLOURS: [FieldColor; 2] = [FieldColor::Red, FieldColor::Blue];

/// One robot seen.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotPercept {
    /// Its uniform colour (red or blue).
    pub team: FieldColor,
    /// Where, on the ground; its regions are its uniform patches.
    pub object: VisualObject,
}

/// Finds the robots in a segmentation.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotDetector {
    /// The constants.
    pub parameters: RobotParameters,
}

impl RobotDetector {
    /// Every robot of either team confident enough, most confident first.
    pub fn detect(&self, segmentation: &Segmentation, camera: &CameraModel) -> Vec<RobotPercept> {
        let parameters = &self.parameters;
        let mut robots = Vec::new();
        let mut patches = Vec::with_capacity(parameters.candidates);
        for team in UNIFORM_COLOURS {
            patches.clear();
            patches.extend(
                segmentation
                    .region_ids_of(team.index())
                    .iter()
                    .take(parameters.candidates)
                    .copied()
                    .filter(|&id| segmentation.region(id).area >= parameters.min_patch_area),
            );
            for group in group_patches(segmentation, &patches, parameters) {
                if let Some(object) = self.robot_of(segmentation, camera, group)
                    && object.confidence >= parameters.min_confidence
                {
                    robots.push(RobotPercept { team, object });
                }
            }
        }
        robots.sort_by(|a, b| b.object.confidence.total_cmp(&a.object.confidence));
        robots
    }

    /// The robot made of the patches `group`.
    fn robot_of(
        &self,
        segmentation: &Segmentation,
        camera: &CameraModel,
        group: Vec<RegionId>,
    ) -> Option<VisualObject> {
        let regions = || group.iter().map(|&id| segmentation.region(id));
        let area: u32 = regions().map(|region| region.area).sum();
        if area == 0 {
            return None;
        }
        let (sum_x, sum_y) = regions().fold((0u64, 0u64), |(x, y), region| (x + region.sum_x, y + region.sum_y));
        let centroid = Point2::new(sum_x as f64 / f64::from(area) + 0.5, sum_y as f64 / f64::from(area) + 0.5);
        let x1 = regions().map(|region| region.x1).min()?;
        let x2 = regions().map(|region| region.x2).max()?;
        let distance = (self.parameters.uniform_pixels_at_one_metre / f64::from(area)).sqrt();
        let bearing = bearing_of_pixel(camera, &centroid);
        let lens = camera.position_in_robot();
        let position = Point3::new(lens.x + distance * bearing.cos(), lens.y + distance * bearing.sin(), 0.0);
        let left_angle = bearing_of_pixel(camera, &Point2::new(f64::from(x1), centroid.y));
        let right_angle = bearing_of_pixel(camera, &Point2::new(f64::from(x2) + 1.0, centroid.y));
        let confidence = f64::from(area) / self.parameters.full_confidence_pixels;
        Some(VisualObject::new(position, left_angle, right_angle, confidence, group))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::{full_frame_camera, segmentation_drawn};

    #[test]
    fn two_teams_robots_are_told_apart_and_the_nearer_is_bigger_and_closer() {
        let camera = full_frame_camera(cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE, 0.0, 0.0);
        let near_red = |x: usize, y: usize| (20..44).contains(&x) && (70..80).contains(&y) && x != 31;
        let far_blue = |x: usize, y: usize| (120..130).contains(&x) && (72..77).contains(&y);
        let segmentation = segmentation_drawn(
            176,
            144,
            FieldColor::Green,
            &[(FieldColor::Red, &near_red), (FieldColor::Blue, &far_blue)],
        );
        let robots = RobotDetector { parameters: RobotParameters::default() }.detect(&segmentation, &camera);
        assert_eq!(robots.len(), 2);
        let (red, blue) = (&robots[0], &robots[1]);
        assert_eq!((red.team, blue.team), (FieldColor::Red, FieldColor::Blue));
        assert_eq!(red.object.region_ids.len(), 2, "the split patch is one robot");
        assert!(red.object.distance < blue.object.distance);
        assert!(red.object.bearing > 0.0 && blue.object.bearing < 0.0);
        assert!((red.object.distance - (250.0f64 / 230.0).sqrt()).abs() < 0.1, "{}", red.object.distance);
        assert!(red.object.left_angle > red.object.bearing && red.object.bearing > red.object.right_angle);
    }
}
