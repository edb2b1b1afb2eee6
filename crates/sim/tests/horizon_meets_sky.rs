//! The horizon of the camera model is where the renderer's far field (the floor beyond the walls,
//! out to infinity) meets the sky.

mod common;

use cmpack_field::Field;
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::render::{CameraEffects, Palette, Surface, fixed_ids};

#[test]
fn every_pixel_above_the_horizon_is_sky_and_every_pixel_below_is_not() {
    // No markers or goals, which stand taller than the lens; nothing else rises above the horizon.
    let mut field = Field::default();
    field.markers.clear();
    let sky = Palette::default().yuv(Surface::Sky).map(|channel| channel.round() as u8);
    let mut columns_crossed = 0;
    for (pose, head) in [
        (Isometry2::new(0.0, 0.0, std::f64::consts::FRAC_PI_2), [0.3, 0.0, 0.0]),
        (Isometry2::new(0.5, -0.5, -1.2), [0.2, 0.4, 0.45]),
        (Isometry2::new(-1.0, 1.0, 2.5), [0.6, -0.3, -0.5]),
    ] {
        let scene = common::scene(field.clone(), pose, head, None, vec![]);
        let view = common::render(&scene, CameraEffects::clean(), 0);
        let horizon = view.camera.horizon();
        for x in 0..176 {
            let mut first_not_sky = None;
            for y in 0..144 {
                let centre = Point2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
                let is_sky_in_picture = view.frame.pixel(x, y) == sky;
                assert_eq!(is_sky_in_picture, view.labels.object_at(x, y) == fixed_ids::SKY);
                if horizon.elevation(&centre).abs() > 1e-9 {
                    assert_eq!(is_sky_in_picture, horizon.is_above(&centre), "pose {pose:?}, pixel ({x}, {y})");
                }
                if !is_sky_in_picture && first_not_sky.is_none() {
                    first_not_sky = Some(y);
                }
            }
            // Where the horizon crosses this column inside the image, the sky ends within a pixel of it.
            if let (Some(y), Some(horizon_v)) = (first_not_sky, horizon.v_at(f64::from(x) + 0.5))
                && (1.0..143.0).contains(&horizon_v)
                && y > 0
            {
                assert!((f64::from(y) - horizon_v).abs() <= 1.0, "column {x}: sky ends at {y}, horizon {horizon_v}");
                columns_crossed += 1;
            }
        }
    }
    assert!(columns_crossed > 300, "{columns_crossed}");
}
