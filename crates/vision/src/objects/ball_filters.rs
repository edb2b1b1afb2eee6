//! The ball's filters of the CMPack'02 report, each a confidence in [0, 1] (the size filter is binary).

use cmpack_field::FieldColor;

use crate::low_level::region::Region;
use crate::objects::BallParameters;
use crate::objects::confidence::{agreement_confidence, falling_ramp, gaussian_falloff};
use crate::objects::ring_histogram::ColorHistogram;

/// Whether the region's box is big enough to be judged at all.
pub fn passes_size_filter(region: &Region, parameters: &BallParameters) -> bool {
    region.box_width() >= parameters.min_width
        && region.box_height() >= parameters.min_height
        && region.area >= parameters.min_area
}

/// How square the box is: a Gaussian fall-off of `1 - short / long`, more lenient if the ball may be cut by the edge.
pub fn squareness_confidence(region: &Region, at_image_edge: bool, parameters: &BallParameters) -> f64 {
    let (width, height) = (f64::from(region.box_width()), f64::from(region.box_height()));
    let sigma = if at_image_edge { parameters.squareness_sigma_at_edge } else { parameters.squareness_sigma };
    gaussian_falloff(1.0 - width.min(height) / width.max(height), sigma)
}

/// How much of the box the region fills against a circle: a fall-off of `area / (pi/4 w h) - 1`, more lenient at the edge.
pub fn circle_fill_confidence(region: &Region, at_image_edge: bool, parameters: &BallParameters) -> f64 {
    let circle_area = std::f64::consts::FRAC_PI_4 * f64::from(region.box_width()) * f64::from(region.box_height());
    let sigma = if at_image_edge { parameters.circle_fill_sigma_at_edge } else { parameters.circle_fill_sigma };
    gaussian_falloff(f64::from(region.area) / circle_area - 1.0, sigma)
}

/// Against the orange fringe on red uniforms near the yellow goal: with yellow on the ring, red there lowers it.
pub fn fringe_confidence(ring: &ColorHistogram, parameters: &BallParameters) -> f64 {
    if ring.fraction_of(&[FieldColor::Yellow]) < parameters.fringe_min_yellow_fraction {
        return 1.0;
    }
    falling_ramp(ring.fraction_of(&[FieldColor::Red]), 0.0, parameters.fringe_red_fraction_at_zero)
}

/// The ball is mostly surrounded by field, wall or robots, and not by the yellow goal.
pub fn surround_confidence(ring: &ColorHistogram, parameters: &BallParameters) -> f64 {
    if ring.total() == 0 {
        return 1.0;
    }
    let surround = [FieldColor::Green, FieldColor::White, FieldColor::Red, FieldColor::Blue];
    let surrounded = (ring.fraction_of(&surround) / parameters.surround_full_fraction).min(1.0);
    let yellow =
        falling_ramp(ring.fraction_of(&[FieldColor::Yellow]), 0.0, parameters.surround_yellow_fraction_at_zero);
    surrounded * yellow
}

/// How well the two location methods agree: a fall-off of their relative difference in distance.
pub fn divergence_confidence(size_distance: f64, plane_distance: f64, parameters: &BallParameters) -> f64 {
    agreement_confidence(size_distance, plane_distance, parameters.divergence_sigma)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::test_maps::segmentation_of;

    fn parameters() -> BallParameters {
        BallParameters::default()
    }

    fn only_orange(rows: &[&str]) -> Region {
        *segmentation_of(rows).regions_of(FieldColor::Orange.index()).next().unwrap()
    }

    #[test]
    fn the_size_filter_needs_three_by_three_and_seven_pixels() {
        assert!(passes_size_filter(&only_orange(&[".o.", "ooo", "ooo"]), &parameters()));
        assert!(!passes_size_filter(&only_orange(&[".o.", "ooo", ".o."]), &parameters()), "5 px");
        assert!(!passes_size_filter(&only_orange(&["oooo", "oooo"]), &parameters()), "2 px tall");
    }

    #[test]
    fn a_round_blob_is_square_and_circle_filled_and_a_long_bar_is_neither() {
        let disc = only_orange(&[".ooo.", "ooooo", "ooooo", "ooooo", ".ooo."]);
        assert!(squareness_confidence(&disc, false, &parameters()) > 0.99);
        assert!(circle_fill_confidence(&disc, false, &parameters()) > 0.8);
        let bar = only_orange(&["oooooooooooo", "oooooooooooo", "oooooooooooo"]);
        assert!(squareness_confidence(&bar, false, &parameters()) < 0.02);
        assert!(
            circle_fill_confidence(&bar, false, &parameters()) < circle_fill_confidence(&disc, false, &parameters())
        );
        let corner = only_orange(&["oooooo", "o.....", "o.....", "o.....", "o.....", "o....."]);
        assert!(circle_fill_confidence(&corner, false, &parameters()) < 0.05);
        assert!(squareness_confidence(&bar, true, &parameters()) > squareness_confidence(&bar, false, &parameters()));
    }

    #[test]
    fn orange_between_red_and_yellow_is_fringe_and_a_ball_on_yellow_is_doubted() {
        let fringe = segmentation_of(&["yyyyyyy", "yyyyyyy", "yyyyyyy", "yyyooyy", "rrrrrrr", "rrrrrrr", "rrrrrrr"]);
        let blob = fringe.regions_of(FieldColor::Orange.index()).next().unwrap();
        let ring = ColorHistogram::of_ring(&fringe, blob, 3);
        assert!(fringe_confidence(&ring, &parameters()) < 0.5);
        assert!(surround_confidence(&ring, &parameters()) < 0.5, "yellow on top");
        let field = segmentation_of(&["ggggggg", "ggggggg", "ggggggg", "gggoggg", "ggggggg", "ggggggg", "ggggggg"]);
        let ball = field.regions_of(FieldColor::Orange.index()).next().unwrap();
        let ring = ColorHistogram::of_ring(&field, ball, 3);
        assert_eq!(fringe_confidence(&ring, &parameters()), 1.0);
        assert_eq!(surround_confidence(&ring, &parameters()), 1.0);
    }

    #[test]
    fn agreeing_distances_are_trusted_and_diverging_ones_are_not() {
        assert!((divergence_confidence(1.0, 1.0, &parameters()) - 1.0).abs() < 1e-12);
        assert!(divergence_confidence(1.0, 1.05, &parameters()) > 0.95);
        assert!(divergence_confidence(0.5, 2.0, &parameters()) < 0.05);
    }
}
