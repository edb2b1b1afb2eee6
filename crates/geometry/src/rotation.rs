//! Right-handed rotations about the coordinate axes, as the design writes them:
//! `rotation_y(a)` with `a > 0` turns +x towards -z (nose down).

use nalgebra::{Matrix3, Rotation3};

use crate::sin_cos;

/// `R_x(angle)`: right-handed rotation about +x (turns +y towards +z).
pub fn rotation_x(angle: f64) -> Rotation3<f64> {
    let (sin, cos) = sin_cos(angle);
    Rotation3::from_matrix_unchecked(Matrix3::new(1.0, 0.0, 0.0, 0.0, cos, -sin, 0.0, sin, cos))
}

/// `R_y(angle)`: right-handed rotation about +y (turns +z towards +x, so +x towards -z).
pub fn rotation_y(angle: f64) -> Rotation3<f64> {
    let (sin, cos) = sin_cos(angle);
    Rotation3::from_matrix_unchecked(Matrix3::new(cos, 0.0, sin, 0.0, 1.0, 0.0, -sin, 0.0, cos))
}

/// `R_z(angle)`: right-handed rotation about +z (turns +x towards +y, counter-clockwise from above).
pub fn rotation_z(angle: f64) -> Rotation3<f64> {
    let (sin, cos) = sin_cos(angle);
    Rotation3::from_matrix_unchecked(Matrix3::new(cos, -sin, 0.0, sin, cos, 0.0, 0.0, 0.0, 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::Vector3;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn each_rotation_is_the_one_about_its_axis() {
        for angle in [-2.5, -0.3, 0.0, 0.7, 3.0] {
            assert_relative_eq!(
                rotation_x(angle),
                Rotation3::from_axis_angle(&Vector3::x_axis(), angle),
                epsilon = 1e-15
            );
            assert_relative_eq!(
                rotation_y(angle),
                Rotation3::from_axis_angle(&Vector3::y_axis(), angle),
                epsilon = 1e-15
            );
            assert_relative_eq!(
                rotation_z(angle),
                Rotation3::from_axis_angle(&Vector3::z_axis(), angle),
                epsilon = 1e-15
            );
        }
    }

    #[test]
    fn positive_y_rotation_points_the_nose_down() {
        let nose = rotation_y(FRAC_PI_2) * Vector3::x();
        assert_relative_eq!(nose, -Vector3::z(), epsilon = 1e-12);
    }

    #[test]
    fn positive_x_rotation_lifts_the_left_side() {
        let left = rotation_x(FRAC_PI_2) * Vector3::y();
        assert_relative_eq!(left, Vector3::z(), epsilon = 1e-12);
    }

    #[test]
    fn positive_z_rotation_turns_left() {
        let forward = rotation_z(FRAC_PI_2) * Vector3::x();
        assert_relative_eq!(forward, Vector3::y(), epsilon = 1e-12);
    }
}
