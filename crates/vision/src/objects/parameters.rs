//! Every constant of the high-level vision's filters, as a TOML file read over built-in defaults
//! (`config/vision/objects.toml` holds the defaults). Pixel counts are in pixels of the frame; angles in radians.

use std::path::Path;

use cmpack_config::{TomlFileError, read_toml_file};
use serde::{Deserialize, Serialize};

/// The parameters of all the detectors.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ObjectParameters {
    /// The ball detector's.
    pub ball: BallParameters,
    /// The marker detector's.
    pub marker: MarkerParameters,
    /// The goal detector's.
    pub goal: GoalParameters,
    /// The robot detector's.
    pub robot: RobotParameters,
}

impl ObjectParameters {
    /// Reads a parameter file; keys it leaves out keep their defaults, unknown keys are an error.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_toml_file(path)
    }
}

/// The ball detector's filters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BallParameters {
    /// How many of the largest orange regions are judged.
    pub candidates: usize,
    /// Size filter: the least box width, pixels.
    pub min_width: u32,
    /// Size filter: the least box height, pixels.
    pub min_height: u32,
    /// Size filter: the least area, pixels.
    pub min_area: u32,
    /// Squareness: fall-off of `1 - short side / long side`.
    pub squareness_sigma: f64,
    /// Squareness: the same for a box touching the image edge (the ball may be cut).
    pub squareness_sigma_at_edge: f64,
    /// Circle filter: fall-off of `area / (circle area in the box) - 1`.
    pub circle_fill_sigma: f64,
    /// Circle filter: the same for a box touching the image edge.
    pub circle_fill_sigma_at_edge: f64,
    /// The histogram filters look at the pixels exactly this far outside the box, pixels.
    pub ring_offset: u32,
    /// Fringe filter: only applies if at least this fraction of the ring is yellow.
    pub fringe_min_yellow_fraction: f64,
    /// Fringe filter: confidence falls from 1 at no red to 0 at this fraction of red in the ring.
    pub fringe_red_fraction_at_zero: f64,
    /// Surround filter: confidence falls from 1 to 0 as the fraction of the ring that is field, wall
    /// or robot falls from this value to zero.
    pub surround_full_fraction: f64,
    /// Surround filter: confidence falls from 1 at no yellow to 0 at this fraction of yellow in the ring.
    pub surround_yellow_fraction_at_zero: f64,
    /// Divergence filter: fall-off of the relative difference between the two location methods' distances.
    pub divergence_sigma: f64,
    /// Confidence added per pixel of area (the report's area / 1000).
    pub confidence_per_pixel: f64,
    /// A ball seen more than this far above the camera's horizontal is rejected, radians (5 deg).
    pub max_elevation: f64,
    /// Balls less confident than this are not reported.
    pub min_confidence: f64,
}

impl Default for BallParameters {
    fn default() -> Self {
        Self {
            candidates: 10,
            min_width: 3,
            min_height: 3,
            min_area: 7,
            squareness_sigma: 0.25,
            squareness_sigma_at_edge: 0.6,
            circle_fill_sigma: 0.2,
            circle_fill_sigma_at_edge: 0.45,
            ring_offset: 3,
            fringe_min_yellow_fraction: 0.05,
            fringe_red_fraction_at_zero: 0.5,
            surround_full_fraction: 0.5,
            surround_yellow_fraction_at_zero: 0.6,
            divergence_sigma: 0.3,
            confidence_per_pixel: 0.001,
            max_elevation: 5f64.to_radians(),
            min_confidence: 0.3,
        }
    }
}

/// The marker detector's filters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MarkerParameters {
    /// How many of the largest regions of each band colour are paired.
    pub candidates: usize,
    /// Bands smaller than this are not paired, pixels.
    pub min_band_area: u32,
    /// Spread filter: the angle between the two bands' ground-projected rays at which the confidence
    /// (a cosine) reaches 0, radians (15 deg).
    pub max_ray_spread: f64,
    /// Size filter: fall-off of `1 - smaller area / larger area`.
    pub size_difference_sigma: f64,
    /// Separation filter: the expected average band area over the squared distance between the band centroids.
    pub area_per_squared_separation: f64,
    /// Separation filter: fall-off of the natural log of the measured over the expected ratio.
    pub separation_log_sigma: f64,
    /// Markers less confident than this are not reported.
    pub min_confidence: f64,
}

impl Default for MarkerParameters {
    fn default() -> Self {
        Self {
            candidates: 10,
            min_band_area: 4,
            max_ray_spread: 15f64.to_radians(),
            size_difference_sigma: 0.35,
            area_per_squared_separation: 1.0,
            separation_log_sigma: 0.5,
            min_confidence: 0.3,
        }
    }
}

/// The goal detector's corner search and filters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GoalParameters {
    /// Goal regions smaller than this are not judged, pixels.
    pub min_area: u32,
    /// Pixels of another colour a scan line of the corner search steps over.
    pub scan_gap: u32,
    /// Steps the 45-degree corner search takes at most.
    pub diagonal_steps: u32,
    /// Centre: the least width/height ratio of the corner rectangle that is fully trusted.
    pub min_ratio: f64,
    /// Centre: the largest fully trusted width/height ratio.
    pub max_ratio: f64,
    /// Centre: fall-off of the natural log of how far the ratio is outside that range.
    pub ratio_log_sigma: f64,
    /// How far beyond an edge the probes for green (below) and for what lies outside look, pixels.
    pub probe_offset: f64,
    /// The fraction of green probes below the goal (or an edge's bottom corner) that is fully trusted.
    pub green_full_fraction: f64,
    /// Edges: fall-off of the angle between an edge and the image's robot-frame vertical, radians.
    pub verticality_sigma: f64,
    /// Edges: the fraction of probes just outside the edge that are neither goal colour nor a
    /// uniform that is fully trusted.
    pub outside_full_fraction: f64,
    /// Edges: fall-off of the relative difference between the distance from the corners' vertical
    /// separation and the distance from the bottom corner on the ground.
    pub distance_divergence_sigma: f64,
    /// A corner within this many pixels of the image's top border may be cut off, pixels.
    pub border_margin: f64,
    /// Goal objects less confident than this are not reported.
    pub min_confidence: f64,
}

impl Default for GoalParameters {
    fn default() -> Self {
        Self {
            min_area: 20,
            scan_gap: 2,
            diagonal_steps: 20,
            min_ratio: 0.4,
            max_ratio: 4.0,
            ratio_log_sigma: 0.4,
            probe_offset: 3.0,
            green_full_fraction: 0.5,
            verticality_sigma: 12f64.to_radians(),
            outside_full_fraction: 0.5,
            distance_divergence_sigma: 0.3,
            border_margin: 1.0,
            min_confidence: 0.3,
        }
    }
}

/// The robot detector's patch merging and distance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RobotParameters {
    /// How many of the largest patches of each uniform colour are considered.
    pub candidates: usize,
    /// Patches smaller than this are ignored, pixels.
    pub min_patch_area: u32,
    /// Two patches sharing scanlines merge if their average horizontal gap is at most this times the
    /// sum of the boxes' widths...
    pub max_gap_per_widths: f64,
    /// ...and the median over the shared scanlines of the longest run of green between them is
    /// shorter than this, pixels.
    pub min_green_separation: u32,
    /// A robot's uniform pixel count at 1 m; the distance is `sqrt(this / pixels)` metres.
    pub uniform_pixels_at_one_metre: f64,
    /// A robot with this many uniform pixels is fully trusted; fewer, proportionally less.
    pub full_confidence_pixels: f64,
    /// Robots less confident than this are not reported.
    pub min_confidence: f64,
}

impl Default for RobotParameters {
    fn default() -> Self {
        Self {
            candidates: 20,
            min_patch_area: 4,
            max_gap_per_widths: 1.5,
            min_green_separation: 2,
            uniform_pixels_at_one_metre: 250.0,
            full_confidence_pixels: 40.0,
            min_confidence: 0.2,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_holds_the_defaults_and_unknown_keys_are_refused() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/vision/objects.toml");
        assert_eq!(ObjectParameters::from_toml_file(&path).unwrap(), ObjectParameters::default());
        let error = cmpack_config::parse_toml::<ObjectParameters>("[ball]\nsize = 3\n", Path::new("p.toml"));
        assert!(error.unwrap_err().to_string().contains("size"));
    }
}
