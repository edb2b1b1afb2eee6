//! The marker's three filters of the CMPack'02 report, over a candidate pair of band regions.

use std::f64::consts::FRAC_PI_2;

use crate::low_level::region::Region;
use crate::objects::MarkerParameters;
use crate::objects::confidence::gaussian_falloff;

/// The two bands lie one above the other: the cosine of the angle between their ground-projected
/// rays (`spread`, radians), scaled so that it falls to 0 at the largest spread allowed.
pub fn ray_spread_confidence(spread: f64, parameters: &MarkerParameters) -> f64 {
    let spread = spread.abs();
    if spread >= parameters.max_ray_spread {
        return 0.0;
    }
    (spread / parameters.max_ray_spread * FRAC_PI_2).cos()
}

/// The two bands are about the same size.
pub fn similar_size_confidence(first: &Region, second: &Region, parameters: &MarkerParameters) -> f64 {
    let (small, large) = (first.area.min(second.area), first.area.max(second.area));
    gaussian_falloff(1.0 - f64::from(small) / f64::from(large.max(1)), parameters.size_difference_sigma)
}

/// The bands' average size fits the square of the distance between their centroids (adjacent bands
/// as tall as they are wide are about one separation on a side).
pub fn separation_confidence(first: &Region, second: &Region, parameters: &MarkerParameters) -> f64 {
    let ((x1, y1), (x2, y2)) = (first.centroid(), second.centroid());
    let squared_separation = (x1 - x2).powi(2) + (y1 - y2).powi(2);
    let average_area = f64::from(first.area + second.area) / 2.0;
    if squared_separation <= 0.0 || parameters.area_per_squared_separation <= 0.0 {
        return 0.0;
    }
    let ratio = average_area / squared_separation / parameters.area_per_squared_separation;
    gaussian_falloff(ratio.ln(), parameters.separation_log_sigma)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::segmentation_of;
    use cmpack_field::FieldColor;

    fn parameters() -> MarkerParameters {
        MarkerParameters::default()
    }

    fn bands(rows: &[&str]) -> (Region, Region) {
        let segmentation = segmentation_of(rows);
        let pink = *segmentation.regions_of(FieldColor::Pink.index()).next().unwrap();
        let yellow = *segmentation.regions_of(FieldColor::Yellow.index()).next().unwrap();
        (pink, yellow)
    }

    #[test]
    fn bands_straight_above_each_other_pass_the_spread_filter_and_skewed_ones_fail() {
        assert_eq!(ray_spread_confidence(0.0, &parameters()), 1.0);
        assert!((ray_spread_confidence(7.5f64.to_radians(), &parameters()) - (FRAC_PI_2 / 2.0).cos()).abs() < 1e-12);
        assert_eq!(ray_spread_confidence(-16f64.to_radians(), &parameters()), 0.0);
    }

    #[test]
    fn two_square_bands_stacked_pass_size_and_separation_and_a_sliver_beside_a_block_does_not() {
        let (pink, yellow) =
            bands(&["..pppp..", "..pppp..", "..pppp..", "..pppp..", "..yyyy..", "..yyyy..", "..yyyy..", "..yyyy.."]);
        assert_eq!(similar_size_confidence(&pink, &yellow, &parameters()), 1.0);
        assert!(separation_confidence(&pink, &yellow, &parameters()) > 0.99);
        let (pink, yellow) =
            bands(&["p.......", "........", "........", "........", "..yyyy..", "..yyyy..", "..yyyy..", "..yyyy.."]);
        assert!(similar_size_confidence(&pink, &yellow, &parameters()) < 0.05);
        assert!(separation_confidence(&pink, &yellow, &parameters()) < 0.05);
    }
}
