//! Scan lines: rays along the ground from the base of the neck at regular angles, and the part of
//! each that the camera sees, as a segment of the image. The image of the ground ray at angle `a`
//! is `r -> project((r cos a, r sin a, 0))`, a projective map of the ground distance `r`, so the
//! visible part is one interval of `r` and every image point of the segment has one ground distance.

use cmpack_aibo::CameraModel;
use cmpack_geometry::frames::{Image, Robot};
use cmpack_geometry::{Point2, Point3, normalize_angle};
use nalgebra::Vector3;

use crate::sonar::SonarParameters;

/// Homogeneous image coordinates below this `w` count as at or behind the lens.
const MIN_DEPTH: f64 = 1e-9;

/// One scan line: its angle around the robot and where it lies in the image.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScanLine {
    /// Index of the line in the full turn: its angle is `index * line_spacing`, normalised.
    pub index: usize,
    /// Direction of the ground ray in the robot frame, radians in (-pi, pi], counter-clockwise from +x.
    pub angle_in_robot: f64,
    /// Ground distance from the base of the neck of the nearest visible point, metres.
    pub near_range: f64,
    /// Ground distance of the farthest visible point, metres.
    pub far_range: f64,
    /// Image point (continuous coordinates) of the nearest visible point.
    pub image_start: Point2<Image>,
    /// Image point of the farthest visible point.
    pub image_end: Point2<Image>,
    /// Homogeneous image point of the ray's origin: the image of range `r` is `origin + r * direction`.
    origin_homogeneous: Vector3<f64>,
    /// Homogeneous image direction of the ray.
    direction_homogeneous: Vector3<f64>,
}

impl ScanLine {
    /// The visible part of the ground ray at `angle_in_robot` from the base of the neck, between the
    /// parameters' ranges and inside the image; `None` when none of it is seen.
    pub fn new(camera: &CameraModel, index: usize, angle_in_robot: f64, parameters: &SonarParameters) -> Option<Self> {
        let camera_to_robot = &camera.camera_to_robot;
        let direction_in_robot =
            cmpack_geometry::Vector3::<Robot>::new(angle_in_robot.cos(), angle_in_robot.sin(), 0.0);
        let origin_in_camera = camera_to_robot.inverse_transform(Point3::origin());
        let direction_in_camera = camera_to_robot.inverse_rotate(direction_in_robot);
        let intrinsics = &camera.intrinsics;
        let homogeneous = |q: Vector3<f64>| {
            Vector3::new(
                intrinsics.centre_u() * q.x - intrinsics.fx * q.y,
                intrinsics.centre_v() * q.x - intrinsics.fy * q.z,
                q.x,
            )
        };
        let origin = homogeneous(origin_in_camera.inner.coords);
        let direction = homogeneous(direction_in_camera.inner);
        let (width, height) = (f64::from(intrinsics.width), f64::from(intrinsics.height));
        // Each condition is `alpha + beta * r >= 0`: in front of the lens, inside the four image borders, in range.
        let conditions = [
            (origin.z - MIN_DEPTH, direction.z),
            (origin.x, direction.x),
            (width * origin.z - origin.x, width * direction.z - direction.x),
            (origin.y, direction.y),
            (height * origin.z - origin.y, height * direction.z - direction.y),
            (-parameters.min_range, 1.0),
            (parameters.max_range, -1.0),
        ];
        let (mut near_range, mut far_range) = (f64::NEG_INFINITY, f64::INFINITY);
        for (alpha, beta) in conditions {
            if beta > 0.0 {
                near_range = near_range.max(-alpha / beta);
            } else if beta < 0.0 {
                far_range = far_range.min(-alpha / beta);
            } else if alpha < 0.0 {
                return None;
            }
        }
        if near_range.partial_cmp(&far_range) != Some(std::cmp::Ordering::Less) {
            return None;
        }
        let image_at = |range: f64| {
            let point = origin + direction * range;
            Point2::new(point.x / point.z, point.y / point.z)
        };
        let line = ScanLine {
            index,
            angle_in_robot,
            near_range,
            far_range,
            image_start: image_at(near_range),
            image_end: image_at(far_range),
            origin_homogeneous: origin,
            direction_homogeneous: direction,
        };
        (line.image_length() >= parameters.min_line_pixels).then_some(line)
    }

    /// Length of the line in the image, pixels.
    pub fn image_length(&self) -> f64 {
        (self.image_end - self.image_start).norm()
    }

    /// The image point of the ground point at `range` along the line.
    pub fn image_at(&self, range: f64) -> Point2<Image> {
        let point = self.origin_homogeneous + self.direction_homogeneous * range;
        Point2::new(point.x / point.z, point.y / point.z)
    }

    /// The ground range of an image point on the line (solving `image_at(r) = point` along whichever
    /// image axis the line changes most along), clamped to the visible part.
    pub fn range_at(&self, image_point: &Point2<Image>) -> f64 {
        let (origin, direction) = (&self.origin_homogeneous, &self.direction_homogeneous);
        // u * (o.z + r d.z) = o.x + r d.x, and likewise for v.
        let by_u = (image_point.x * direction.z - direction.x, origin.x - image_point.x * origin.z);
        let by_v = (image_point.y * direction.z - direction.y, origin.y - image_point.y * origin.z);
        let (denominator, numerator) = if by_u.0.abs() >= by_v.0.abs() { by_u } else { by_v };
        (numerator / denominator).clamp(self.near_range, self.far_range)
    }
}

/// The visible scan lines of a camera, one per `line_spacing` around the robot, in index order,
/// written into `lines` (cleared first). The parameters must be valid.
pub fn visible_scan_lines(camera: &CameraModel, parameters: &SonarParameters, lines: &mut Vec<ScanLine>) {
    lines.clear();
    let count = parameters.line_count().unwrap_or(0);
    for index in 0..count {
        let angle = normalize_angle(index as f64 * parameters.line_spacing);
        if let Some(line) = ScanLine::new(camera, index, angle, parameters) {
            lines.push(line);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
    use proptest::prelude::*;

    fn camera(tilt: f64, pan: f64, roll: f64) -> CameraModel {
        let head = HeadGeometry::default();
        CameraModel::new(&head, &BodyPosture::default(), &HeadAngles::new(tilt, pan, roll, &head).unwrap())
    }

    #[test]
    fn a_level_camera_sees_the_lines_ahead_and_none_behind() {
        let mut lines = Vec::new();
        visible_scan_lines(&camera(0.0, 0.0, 0.0), &SonarParameters::default(), &mut lines);
        let angles: Vec<f64> = lines.iter().map(|line| line.angle_in_robot.to_degrees().round()).collect();
        assert!(angles.contains(&0.0) && angles.contains(&25.0) && angles.contains(&-25.0), "{angles:?}");
        assert!(angles.iter().all(|angle| angle.abs() <= 35.0), "{angles:?}");
        let ahead = lines.iter().find(|line| line.index == 0).unwrap();
        // Straight ahead the line runs up the image's middle column from the bottom border to the 5 m point.
        assert!((ahead.image_start.x - 88.0).abs() < 1e-6 && (ahead.image_start.y - 144.0).abs() < 1e-6);
        assert!((ahead.far_range - 5.0).abs() < 1e-9 && ahead.image_end.y < 72.0 + 10.0);
    }

    #[test]
    fn a_camera_looking_at_the_sky_sees_no_lines() {
        let mut lines = Vec::new();
        visible_scan_lines(&camera(0.7, 0.0, 0.0), &SonarParameters::default(), &mut lines);
        assert!(lines.is_empty());
    }

    proptest! {
        #[test]
        fn every_point_of_a_line_is_the_image_of_its_ground_point_and_lies_in_the_image(
            tilt in -1.4f64..0.3, pan in -1.5f64..1.5, roll in -0.5f64..0.5, fraction in 0.0f64..1.0,
        ) {
            let camera = camera(tilt, pan, roll);
            let mut lines = Vec::new();
            visible_scan_lines(&camera, &SonarParameters::default(), &mut lines);
            for line in &lines {
                let range = line.near_range + fraction * (line.far_range - line.near_range);
                let ground = Point3::new(range * line.angle_in_robot.cos(), range * line.angle_in_robot.sin(), 0.0);
                let projected = camera.project(&ground).unwrap();
                let on_line = line.image_at(range);
                prop_assert!((projected - on_line).norm() < 1e-6, "{projected} vs {on_line}");
                prop_assert!(on_line.x > -1e-6 && on_line.x < 176.0 + 1e-6 && on_line.y > -1e-6 && on_line.y < 144.0 + 1e-6);
                prop_assert!((line.range_at(&on_line) - range).abs() < 1e-6 * (1.0 + range));
            }
        }
    }
}
