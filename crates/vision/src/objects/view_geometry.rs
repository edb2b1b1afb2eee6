//! Image geometry shared by the detectors: bearings and elevations of pixels, the colour under a
//! pixel, and locating a vertical segment of known length from the rays through its two ends.

use cmpack_aibo::CameraModel;
use cmpack_geometry::frames::{Image, Robot};
use cmpack_geometry::{Point2, Point3};

use crate::low_level::segmenter::Segmentation;

/// Bearing of the ray through `pixel`, seen from the camera, radians counter-clockwise from robot +x.
pub fn bearing_of_pixel(camera: &CameraModel, pixel: &Point2<Image>) -> f64 {
    let direction = camera.ray_through(pixel).direction;
    direction.y.atan2(direction.x)
}

/// Elevation of the ray through `pixel` above the camera's horizontal plane, radians.
pub fn elevation_of_pixel(camera: &CameraModel, pixel: &Point2<Image>) -> f64 {
    let direction = camera.ray_through(pixel).direction;
    direction.z.atan2(direction.x.hypot(direction.y))
}

/// The colour class of pixel (`x`, `y`), or `None` off the image.
pub fn color_at(segmentation: &Segmentation, x: i64, y: i64) -> Option<u8> {
    let (width, height) = (segmentation.width() as i64, segmentation.height() as i64);
    if x < 0 || y < 0 || x >= width || y >= height {
        return None;
    }
    Some(segmentation.color_map()[(y * width + x) as usize])
}

/// Where the lower end of a vertical segment `length` long lies in the robot frame, given the pixels
/// of its upper and lower ends: both rays are made coplanar in the vertical plane of their average
/// bearing, and the upper end is put `length` directly above the lower. `None` if the rays do not
/// open upwards (the upper pixel is not above the lower one in the world).
pub fn locate_vertical_segment(
    camera: &CameraModel,
    top_pixel: &Point2<Image>,
    bottom_pixel: &Point2<Image>,
    length: f64,
) -> Option<Point3<Robot>> {
    let top = camera.ray_through(top_pixel).direction;
    let bottom = camera.ray_through(bottom_pixel).direction;
    let (top_horizontal, bottom_horizontal) = (top.xy(), bottom.xy());
    let average = top_horizontal.try_normalize(1e-12)? + bottom_horizontal.try_normalize(1e-12)?;
    let along = average.try_normalize(1e-12)?;
    let (top_run, bottom_run) = (top_horizontal.dot(&along), bottom_horizontal.dot(&along));
    if top_run <= 1e-9 || bottom_run <= 1e-9 {
        return None;
    }
    let slope_difference = top.z / top_run - bottom.z / bottom_run;
    if slope_difference <= 1e-9 {
        return None;
    }
    let horizontal_distance = length / slope_difference;
    let camera_position = camera.position_in_robot();
    Some(Point3::new(
        camera_position.x + along.x * horizontal_distance,
        camera_position.y + along.y * horizontal_distance,
        camera_position.z + horizontal_distance * bottom.z / bottom_run,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::full_frame_camera;

    #[test]
    fn a_vertical_segment_is_found_where_it_stands() {
        let camera = full_frame_camera(-0.2, 0.4, 0.1);
        let bottom = Point3::new(1.2, 0.5, 0.2);
        let top = bottom + cmpack_geometry::Vector3::new(0.0, 0.0, 0.1);
        let (top_pixel, bottom_pixel) = (camera.project(&top).unwrap(), camera.project(&bottom).unwrap());
        let found = locate_vertical_segment(&camera, &top_pixel, &bottom_pixel, 0.1).unwrap();
        assert!((found - bottom).norm() < 1e-9, "{found}");
        assert!(locate_vertical_segment(&camera, &bottom_pixel, &top_pixel, 0.1).is_none());
    }

    proptest::proptest! {
        #[test]
        fn any_vertical_segment_in_view_is_found_where_it_stands(
            tilt in -1.2f64..0.7, pan in -1.5f64..1.5, roll in -0.4f64..0.4,
            distance in 0.3f64..4.0, direction in -3.1f64..3.1, height in 0.0f64..0.4,
        ) {
            let camera = full_frame_camera(tilt, pan, roll);
            let lens = camera.position_in_robot();
            let bottom = Point3::new(lens.x + distance * direction.cos(), lens.y + distance * direction.sin(), height);
            let top = bottom + cmpack_geometry::Vector3::new(0.0, 0.0, 0.1);
            if let (Some(top_pixel), Some(bottom_pixel)) = (camera.project(&top), camera.project(&bottom)) {
                let found = locate_vertical_segment(&camera, &top_pixel, &bottom_pixel, 0.1).unwrap();
                proptest::prop_assert!((found - bottom).norm() < 1e-6 * (1.0 + distance), "{} vs {}", found, bottom);
            }
        }
    }

    #[test]
    fn bearings_and_elevations_of_the_image_centre_of_a_level_camera_are_zero() {
        let camera = full_frame_camera(cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE, 0.0, 0.0);
        let centre = Point2::new(88.0, 72.0);
        assert!(bearing_of_pixel(&camera, &centre).abs() < 1e-9);
        assert!(elevation_of_pixel(&camera, &centre).abs() < 1e-9);
        assert!(bearing_of_pixel(&camera, &Point2::new(0.0, 72.0)) > 0.4);
    }
}
