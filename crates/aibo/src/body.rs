//! The ERS-210 body numbers, with the design's defaults and a TOML loader.

use std::path::Path;

use cmpack_config::{TomlFileError, read_toml_file};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::{JointLimit, Leg};

/// The leg model of the design's section 3: for the left legs, in the body frame
/// (origin at the body centre, body level); right legs mirror them in y.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LegGeometry {
    /// Left front shoulder in the body frame; the other shoulders mirror it in x and y, metres.
    pub left_front_shoulder: [f64; 3],
    /// Upper limb vector `u` of the left front leg, metres.
    pub front_upper: [f64; 3],
    /// Upper limb vector `u` of the left hind leg, metres.
    pub hind_upper: [f64; 3],
    /// Lower limb vector `l` (knee to paw) of the left front leg, metres.
    pub front_lower: [f64; 3],
    /// Lower limb vector `l` (knee to paw) of the left hind leg, metres.
    pub hind_lower: [f64; 3],
    /// Rotator joint range.
    pub rotator: JointLimit,
    /// Shoulder joint range.
    pub shoulder: JointLimit,
    /// Knee joint range.
    pub knee: JointLimit,
}

impl Default for LegGeometry {
    fn default() -> Self {
        Self {
            left_front_shoulder: [0.0595, 0.0592, 0.0],
            front_upper: [0.0128, 0.0005, -0.064],
            hind_upper: [-0.0128, 0.0005, -0.064],
            front_lower: [-0.01888, 0.0, -0.066],
            hind_lower: [0.02936, 0.0, -0.07088],
            rotator: JointLimit::from_degrees(-117.0, 117.0),
            shoulder: JointLimit::from_degrees(-11.0, 89.0),
            knee: JointLimit::from_degrees(-27.0, 147.0),
        }
    }
}

/// A leg's three vectors in the body frame, already mirrored for its side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegVectors {
    /// Shoulder joint position in the body frame, metres.
    pub shoulder: Vector3<f64>,
    /// Upper limb `u`, metres.
    pub upper: Vector3<f64>,
    /// Lower limb `l`, metres.
    pub lower: Vector3<f64>,
}

impl LegGeometry {
    /// The shoulder, upper and lower vectors of `leg`, with right legs mirrored in y and hind
    /// shoulders mirrored in x.
    pub fn vectors(&self, leg: Leg) -> LegVectors {
        let side = Vector3::new(1.0, leg.side_sign(), 1.0);
        let shoulder_x_sign = if leg.is_front() { 1.0 } else { -1.0 };
        let [sx, sy, sz] = self.left_front_shoulder;
        let (upper, lower) =
            if leg.is_front() { (self.front_upper, self.front_lower) } else { (self.hind_upper, self.hind_lower) };
        LegVectors {
            shoulder: Vector3::new(shoulder_x_sign * sx, sy, sz).component_mul(&side),
            upper: Vector3::from(upper).component_mul(&side),
            lower: Vector3::from(lower).component_mul(&side),
        }
    }
}

/// The head chain's fixed offsets and joint ranges, and the camera's numbers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HeadGeometry {
    /// Body centre to the base of the neck, in the body frame, metres.
    pub body_centre_to_neck: [f64; 3],
    /// Neck to the camera lens, in the head frame, metres.
    pub neck_to_camera: [f64; 3],
    /// Head tilt range (positive looks up).
    pub tilt: JointLimit,
    /// Head pan range (positive looks left).
    pub pan: JointLimit,
    /// Head roll range.
    pub roll: JointLimit,
    /// Camera image width, pixels.
    pub image_width: u32,
    /// Camera image height, pixels.
    pub image_height: u32,
    /// Horizontal field of view, radians.
    pub horizontal_fov: f64,
    /// Vertical field of view, radians.
    pub vertical_fov: f64,
    /// Camera frame rate, frames per second.
    pub frame_rate: f64,
}

impl Default for HeadGeometry {
    fn default() -> Self {
        Self {
            body_centre_to_neck: [0.075, 0.0, 0.050],
            neck_to_camera: [0.0666, 0.0, 0.048],
            tilt: JointLimit::from_degrees(-82.0, 43.0),
            pan: JointLimit::from_degrees(-89.6, 89.6),
            roll: JointLimit::from_degrees(-29.0, 29.0),
            image_width: 176,
            image_height: 144,
            horizontal_fov: 57.6f64.to_radians(),
            vertical_fov: 47.8f64.to_radians(),
            frame_rate: 25.0,
        }
    }
}

/// Every body number of the ERS-210 that cmpack uses.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Ers210Body {
    /// The four legs.
    pub legs: LegGeometry,
    /// The head and camera.
    pub head: HeadGeometry,
}

impl Ers210Body {
    /// Reads a TOML body file; keys it does not set keep their defaults, unknown keys are an error.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_toml_file(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn right_hind_leg_mirrors_the_left_front_numbers() {
        let vectors = LegGeometry::default().vectors(Leg::Rh);
        assert_eq!(vectors.shoulder, Vector3::new(-0.0595, -0.0592, 0.0));
        assert_eq!(vectors.upper, Vector3::new(-0.0128, -0.0005, -0.064));
        assert_eq!(vectors.lower, Vector3::new(0.02936, 0.0, -0.07088));
    }

    #[test]
    fn a_partial_file_keeps_other_defaults_and_unknown_keys_fail() {
        let body: Ers210Body = cmpack_config::parse_toml("[head]\nimage_width = 208\n", Path::new("b.toml")).unwrap();
        assert_eq!(body.head.image_width, 208);
        assert_eq!(body.head.image_height, 144);
        let error = cmpack_config::parse_toml::<Ers210Body>("[head]\nwidth = 208\n", Path::new("b.toml"))
            .unwrap_err()
            .to_string();
        assert!(error.contains("width") && error.contains("line 2"), "{error}");
    }
}
